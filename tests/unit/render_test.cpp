// Off-screen rendering: image size and background, a box's silhouette against its analytic
// projection, depth order, determinism, PNG round trip, overlays, and clear errors for bad
// cameras, bad plans and a context that cannot be created.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "render/camera.h"
#include "render/plan_overlays.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "test_util.h"

namespace graspsim::render {
namespace {

// One context for the whole suite (creation compiles shaders: tens of ms).
Renderer& renderer() {
  static Renderer r([] {
    RenderOptions o;
    o.floor = false;  // tests look at bodies against the background
    return o;
  }());
  return r;
}

Camera frontCamera(int w = 320, int h = 240) {
  Camera c;
  c.name = "test";
  c.position = {0, -3, 0.5};
  c.target = {0, 0, 0.5};
  c.up = {0, 0, 1};
  c.fov_deg = 40;
  c.width = w;
  c.height = h;
  return c;
}

Solid box(const Eigen::Vector3d& size, const Eigen::Vector3d& centre, const Eigen::Vector4d& rgba) {
  Solid s;
  s.shape = Shape::box(size);
  s.X_WS.translation() = centre;
  s.rgba = rgba;
  return s;
}

bool isBackground(const Image& img, int x, int y, const Eigen::Vector3i& bg) {
  const auto p = img.at(x, y);
  return p[0] == bg[0] && p[1] == bg[1] && p[2] == bg[2];
}

int countForeground(const Image& img, const Eigen::Vector3i& bg) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += !isBackground(img, x, y, bg);
  return n;
}

TEST(Render, ImageSizeAndBackgroundColour) {
  const Image img = renderer().render(DrawList{}, frontCamera(320, 240));
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 240);
  ASSERT_EQ(img.rgba.size(), 320u * 240u * 4u);
  const Eigen::Vector3i bg = backgroundBytes(renderer().options());
  EXPECT_EQ(countForeground(img, bg), 0);
  EXPECT_EQ(img.at(0, 0)[3], 255);
  EXPECT_EQ(img.at(319, 239)[3], 255);
  EXPECT_NE(renderer().glVersion().find("4.5"), std::string::npos) << renderer().glVersion();
}

// A box seen face-on from its axis shows only its front face: a rectangle whose projection is
// known exactly. Pixels the rectangle's outline passes through may go either way (partly
// covered), so the count may differ from the analytic area by at most the outline's length in
// pixels (plus the four corners).
void expectSilhouette(const RenderOptions& options) {
  Renderer dut(options);
  const Camera cam = frontCamera(320, 240);
  const Eigen::Vector3d size(0.8, 0.2, 0.6), centre(0.1, 0, 0.55);  // front face at y = -0.1
  DrawList list;
  list.solids.push_back(box(size, centre, {0.2, 0.4, 0.8, 1}));
  const Image img = dut.render(list, cam);

  const double d = 3.0 - 0.5 * size.y();  // camera to front face (m)
  const double f_px = 0.5 * cam.height / std::tan(0.5 * cam.fov_deg * M_PI / 180.0);
  const double w_px = size.x() / d * f_px, h_px = size.z() / d * f_px;
  const double analytic = w_px * h_px, outline = 2.0 * (w_px + h_px) + 4.0;
  const int count = countForeground(img, backgroundBytes(options));
  EXPECT_NEAR(count, analytic, outline) << "samples " << options.samples << ": " << count << " px vs " << analytic;
  ::testing::Test::RecordProperty("pixels_samples_" + std::to_string(options.samples), count);
  // (With this camera and box the silhouette is ~6200 px and the outline tolerance ~5 % of it.)

  // Where: the painted pixels' bounding rectangle is the projected one, within a pixel.
  const Eigen::Vector3d h = 0.5 * size;
  const auto lo = projectToPixel(cam, centre + Eigen::Vector3d(-h.x(), -h.y(), h.z()));  // top left corner
  const auto hi = projectToPixel(cam, centre + Eigen::Vector3d(h.x(), -h.y(), -h.z()));  // bottom right
  ASSERT_TRUE(lo && hi);
  int x0 = img.width, x1 = -1, y0 = img.height, y1 = -1;
  const Eigen::Vector3i bg = backgroundBytes(options);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (!isBackground(img, x, y, bg)) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  EXPECT_NEAR(x0, (*lo).x(), 1.0);
  EXPECT_NEAR(x1 + 1, (*hi).x(), 1.0);
  EXPECT_NEAR(y0, (*lo).y(), 1.0);
  EXPECT_NEAR(y1 + 1, (*hi).y(), 1.0);
}

TEST(Render, BoxSilhouetteMatchesAnalyticProjection) {
  RenderOptions o;
  o.floor = false;
  o.samples = 0;
  expectSilhouette(o);
  o.samples = 4;
  expectSilhouette(o);
}

TEST(Render, NearBoxHidesFarBoxInEitherDrawOrder) {
  const Camera cam = frontCamera();
  const Solid near_box = box({0.3, 0.1, 0.3}, {0, -0.5, 0.5}, {0.9, 0.1, 0.1, 1});
  const Solid far_box = box({1.0, 0.1, 0.8}, {0, 0.5, 0.5}, {0.1, 0.8, 0.1, 1});
  for (bool near_first : {true, false}) {
    DrawList list;
    list.solids = near_first ? std::vector<Solid>{near_box, far_box} : std::vector<Solid>{far_box, near_box};
    const Image img = renderer().render(list, cam);
    const auto centre = img.at(cam.width / 2, cam.height / 2);
    EXPECT_GT(centre[0], centre[1] + 60) << "near (red) box should be in front, near_first=" << near_first;
    // Beside the near box, the far box shows.
    const auto side = projectToPixel(cam, {0.35, 0.45, 0.5});
    ASSERT_TRUE(side);
    const auto p = img.at(static_cast<int>((*side).x()), static_cast<int>((*side).y()));
    EXPECT_GT(p[1], p[0] + 60) << "far (green) box beside it";
  }
}

TEST(Render, SameInputGivesIdenticalImage) {
  const auto scene = loadScene(test::sourcePath("scenes/kitchen_drawer_cup.yaml"));
  const Camera* cam = scene->findCamera("front");
  ASSERT_NE(cam, nullptr);
  Renderer a, b;  // default options: floor, multisampling
  const Image first = a.renderFrame(*scene, scene->q_start, scene->object.X_WO, *cam);
  const Image again = a.renderFrame(*scene, scene->q_start, scene->object.X_WO, *cam);
  const Image other = b.renderFrame(*scene, scene->q_start, scene->object.X_WO, *cam);
  EXPECT_TRUE(first == again);
  EXPECT_TRUE(first == other);
  // Geometry is uploaded once: a second frame adds nothing to the cache.
  const int cached = a.cachedMeshes();
  a.renderFrame(*scene, scene->q_start, scene->object.X_WO, *cam);
  EXPECT_EQ(a.cachedMeshes(), cached);
  // A different joint state changes the picture.
  Eigen::VectorXd q = scene->q_start;
  q[scene->robot->model.joints[scene->robot->model.findJoint("Elbow_R")].q_index] += 0.8;
  EXPECT_FALSE(a.renderFrame(*scene, q, scene->object.X_WO, *cam) == first);
}

TEST(Render, SceneDescriptionListsBodiesObjectAndLinks) {
  const auto scene = loadScene(test::sourcePath("scenes/kitchen_drawer_cup.yaml"));
  const DrawList list = describeScene(*scene, scene->q_start, scene->object.X_WO);
  std::size_t visuals = 0;
  for (const Link& l : scene->robot->model.links) visuals += l.visual.size();
  ASSERT_EQ(list.solids.size(), scene->environment.size() + 1 + visuals);
  for (std::size_t i = 0; i < scene->environment.size(); ++i)
    EXPECT_TRUE(list.solids[i].X_WS.isApprox(scene->environment[i].X_WB)) << i;
  EXPECT_EQ(list.solids[scene->environment.size()].shape.mesh, scene->object.mesh);
  // compare_free's object has a separate simulator mesh (the clean solid): use_sim_mesh draws it.
  const auto free_scene = loadScene(test::sourcePath("scenes/compare_free.yaml"));
  ASSERT_NE(free_scene->object.sim_mesh, free_scene->object.mesh);
  SceneStyle sim;
  sim.use_sim_mesh = true;
  const DrawList sim_list = describeScene(*free_scene, free_scene->q_start, free_scene->object.X_WO, sim);
  EXPECT_EQ(sim_list.solids[free_scene->environment.size()].shape.mesh, free_scene->object.sim_mesh);
}

TEST(Render, BadCameraGivesClearError) {
  DrawList list;
  auto errorFor = [&](auto change) {
    Camera c = frontCamera();
    c.name = "bad";
    change(c);
    return test::errorOf([&] { renderer().render(list, c); });
  };
  EXPECT_NE(errorFor([](Camera& c) { c.fov_deg = 0; }).find("camera 'bad': fov_deg must lie in (0, 180)"), std::string::npos);
  EXPECT_NE(errorFor([](Camera& c) { c.fov_deg = 180; }).find("fov_deg"), std::string::npos);
  EXPECT_NE(errorFor([](Camera& c) { c.target = c.position; }).find("coincides with the position"), std::string::npos);
  EXPECT_NE(errorFor([](Camera& c) { c.up = {0, 1, 0}; }).find("parallel to the view direction"), std::string::npos);
  EXPECT_NE(errorFor([](Camera& c) { c.width = 0; }).find("image size must be"), std::string::npos);
  EXPECT_NE(errorFor([](Camera& c) { c.position.x() = NAN; }).find("position is not finite"), std::string::npos);
  // A wrong joint vector for the robot, too.
  const auto scene = loadScene(test::sourcePath("scenes/kitchen_drawer_cup.yaml"));
  EXPECT_NE(test::errorOf([&] { renderer().renderFrame(*scene, Eigen::VectorXd::Zero(3), scene->object.X_WO, frontCamera()); })
                .find("joint vector has 3 values"),
            std::string::npos);
}

TEST(Render, ContextThatCannotBeCreatedGivesClearError) {
  RenderOptions o;
  o.gl_major = 4;
  o.gl_minor = 6;  // llvmpipe in Mesa 22 offers 4.5 at most
  EXPECT_NE(test::errorOf([&] { Renderer r(o); }).find("OSMesa: cannot create an OpenGL 4.6 core-profile context"),
            std::string::npos);
  // An unavailable Gallium driver would crash Mesa; the renderer refuses it first.
  const char* old = std::getenv("GALLIUM_DRIVER");
  const std::string saved = old ? old : "";
  setenv("GALLIUM_DRIVER", "zink", 1);
  const std::string msg = test::errorOf([] { Renderer r; });
  if (old) setenv("GALLIUM_DRIVER", saved.c_str(), 1); else unsetenv("GALLIUM_DRIVER");
  EXPECT_NE(msg.find("OSMesa: GALLIUM_DRIVER=zink"), std::string::npos) << msg;
}

TEST(Render, PngRoundTripAndUnwritablePath) {
  const auto dir = test::scratchDir();
  DrawList list;
  list.solids.push_back(box({0.5, 0.2, 0.5}, {0, 0, 0.5}, {0.9, 0.5, 0.1, 1}));
  const Image img = renderer().render(list, frontCamera(160, 120));
  const std::string path = (dir / "box.png").string();
  writePng(img, path);
  const Image back = readPng(path);
  EXPECT_TRUE(back == img);  // RGB written, alpha 255 restored
  PngOptions keep;
  keep.keep_alpha = true;
  keep.compression_level = 6;
  writePng(img, (dir / "box_rgba.png").string(), keep);
  EXPECT_TRUE(readPng((dir / "box_rgba.png").string()) == img);
  EXPECT_NE(test::errorOf([&] { writePng(img, (dir / "no_such_dir" / "x.png").string()); }).find("cannot open for writing"),
            std::string::npos);
  EXPECT_NE(test::errorOf([&] { writePng(Image{}, path); }).find("empty or inconsistent image"), std::string::npos);
}

TEST(RenderOverlays, NamesAndMissingPlanFields) {
  EXPECT_EQ(parseOverlayList("tree,path,tree", "--overlay"), (std::vector<Overlay>{Overlay::Tree, Overlay::Path}));
  EXPECT_TRUE(parseOverlayList("", "--overlay").empty());
  EXPECT_NE(test::errorOf([] { parseOverlayList("tree,bogus", "--overlay"); }).find("--overlay: unknown overlay 'bogus'"),
            std::string::npos);
  EXPECT_NE(test::errorOf([] { planStateFromName("end", "--state"); }).find("unknown state 'end'"), std::string::npos);

  const auto scene = loadScene(test::sourcePath("scenes/kitchen_drawer_cup.yaml"));
  const Plan empty;
  auto msg = [&](Overlay o) { return test::errorOf([&] { planOverlays(*scene, empty, {o}, "p.json"); }); };
  EXPECT_NE(msg(Overlay::Tree).find("p.json: search.tree_edges is empty"), std::string::npos);
  EXPECT_NE(msg(Overlay::Approach).find("p.json: search.approach_edges is empty"), std::string::npos);
  EXPECT_NE(msg(Overlay::Path).find("p.json: arms: the plan has no arm"), std::string::npos);
  EXPECT_NE(msg(Overlay::Cones).find("p.json: grasp.contacts is empty"), std::string::npos);
  EXPECT_NE(msg(Overlay::Sphere).find("p.json: stats.approach_sphere_counts is empty"), std::string::npos);
  EXPECT_NE(test::errorOf([&] { planConfiguration(*scene, empty, PlanState::Grasp, "p.json"); }).find("the plan has no arm"),
            std::string::npos);
  Plan bad_counts;
  bad_counts.stats.approach_sphere_counts = {1, 2, 3};
  EXPECT_NE(test::errorOf([&] { planOverlays(*scene, bad_counts, {Overlay::Sphere}, "p.json"); }).find("has 3 entries"),
            std::string::npos);
}

TEST(RenderOverlays, PlanOverlaysFollowTheHandAndShow) {
  const auto scene = loadScene(test::sourcePath("scenes/kitchen_drawer_cup.yaml"));
  const JointGroup& group = scene->groupForHand("right");
  const RobotModel& model = scene->robot->model;
  // A made-up two-segment plan for the right arm.
  Plan plan;
  PlanArm arm;
  arm.hand = "right";
  arm.group = group.name;
  for (int j : group.joints) arm.joint_names.push_back(model.joints[j].name);
  const Eigen::VectorXd q0 = group.gather(scene->q_start);
  Eigen::VectorXd q1 = q0, q2 = q0;
  q1[4] += 0.3;
  q2[6] -= 0.4;
  arm.path = {q0, q1, q2};
  arm.pruned_path = {q0, q2};
  arm.grasp.hand_joint_values = {{"Thumb_R_J0", 0.5}};
  arm.grasp.contacts = {{scene->object.X_WO.translation() + Eigen::Vector3d(0.045, 0, 0.05), Eigen::Vector3d::UnitX(), "x"}};
  plan.arms = {arm};
  plan.grasp = arm.grasp;
  plan.stats.approach_sphere_counts.assign(320, 0);
  plan.stats.approach_sphere_counts[7] = 9;

  // The traced path starts and ends at the GCP of the end configurations.
  const auto trace = gcpTrace(*scene, arm, arm.path, 0.02, "p.json");
  EXPECT_GE(trace.size(), 30u);  // 0.3 and 0.4 rad in 0.02 steps
  RobotState st;
  st.q = scene->q_start;
  updateKinematics(model, scene->X_WR, st);
  const int gcp = scene->robot->requireHand("right", "").gcp_frame;
  EXPECT_LT((trace.front() - framePose(model, st, gcp).translation()).norm(), 1e-12);
  const Eigen::VectorXd q_grasp = planConfiguration(*scene, plan, PlanState::Grasp, "p.json");
  st.q = q_grasp;
  updateKinematics(model, scene->X_WR, st);
  EXPECT_LT((trace.back() - framePose(model, st, gcp).translation()).norm(), 1e-9);
  EXPECT_EQ(q_grasp[model.joints[model.findJoint("Thumb_R_J0")].q_index], 0.5);

  // The cone opens along +n with half-angle atan(mu).
  const auto cones = frictionCones(plan.grasp.contacts, 0.6, 0.03, {1, 1, 0, 0.7});
  ASSERT_EQ(cones.size(), 1u);
  const auto& cm = *cones[0].shape.mesh;
  EXPECT_NEAR((cones[0].X_WS * cm.vertices[0] - plan.grasp.contacts[0].p).norm(), 0.0, 1e-12);  // apex at the contact
  const Eigen::Vector3d rim = cones[0].X_WS * cm.vertices[1] - plan.grasp.contacts[0].p;
  EXPECT_NEAR(std::atan2(rim.cross(Eigen::Vector3d::UnitX()).norm(), rim.dot(Eigen::Vector3d::UnitX())), std::atan(0.6), 1e-9);

  // Every overlay renders, and changes the picture.
  const Overlays ov = planOverlays(*scene, plan, {Overlay::Path, Overlay::Cones, Overlay::Sphere}, "p.json");
  EXPECT_EQ(ov.lines.size(), 2u);
  EXPECT_EQ(ov.patches.size(), 1u);
  const Camera* cam = scene->findCamera("front");
  const Image plain = renderer().renderFrame(*scene, q_grasp, scene->object.X_WO, *cam);
  const Image marked = renderer().renderFrame(*scene, q_grasp, scene->object.X_WO, *cam, ov);
  EXPECT_FALSE(plain == marked);

  // Overlay meshes rebuilt every frame do not pile up in the cache.
  Renderer dut;
  dut.renderFrame(*scene, q_grasp, scene->object.X_WO, *cam);
  const int scene_meshes = dut.cachedMeshes();
  for (int i = 0; i < 40; ++i)
    dut.renderFrame(*scene, q_grasp, scene->object.X_WO, *cam, planOverlays(*scene, plan, {Overlay::Cones}, "p.json"));
  EXPECT_LE(dut.cachedMeshes(), scene_meshes + 17);  // a mesh unused for 16 frames is dropped
}

TEST(RenderOverlays, LinesAreDrawnInTheirColour) {
  Overlays ov;
  ov.lines.push_back({{{Eigen::Vector3d(-0.5, 0, 0.5), Eigen::Vector3d(0.5, 0, 0.5)}}, {0, 0, 1, 1}, 3.0});
  const Image img = renderer().render(DrawList{}, frontCamera(), ov);
  const auto p = img.at(160, 120);
  EXPECT_LT(p[0], 40);
  EXPECT_GT(p[2], 200);
}

}  // namespace
}  // namespace graspsim::render
