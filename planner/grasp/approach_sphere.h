#pragma once
// ApproachSphere (Vahrenkamp et al., Sec. III-B): a geodesic sphere centred on the object whose
// faces discretise approach directions. Tree nodes whose GCP lies within a radius of the object
// are filed under the face that the direction (object centre -> GCP) passes through. A grasp
// attempt draws a face roughly uniformly among the non-empty ones, preferring the least used,
// and then one of its nodes; each node is used once. So approach directions are tried evenly
// around the object however densely the tree covers each of them. That is the paper's draw
// (draw()). drawLearned() also learns from what the attempts of each face came to: behind an
// obstacle nearly every approach ends on the obstacle, and drawing those faces as often as the
// open ones spends most attempts there.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>
#include <vector>

namespace graspsim {

/// A geodesic sphere: an icosahedron whose faces are split into 4 `subdivisions` times and
/// projected onto the unit sphere (20 * 4^s faces: 320 for s = 2, 1280 for s = 3).
struct GeodesicSphere {
  std::vector<Eigen::Vector3d> vertices;   ///< unit vectors
  std::vector<Eigen::Vector3i> faces;      ///< counter-clockwise seen from outside
  std::vector<Eigen::Vector3d> centroids;  ///< unit face-centre directions
};
GeodesicSphere makeGeodesicSphere(int subdivisions);

class ApproachSphere {
 public:
  /// Sphere of 20 * 4^subdivisions faces around `centre_W`; nodes whose GCP lies farther than
  /// `radius` from the centre are not filed.
  ApproachSphere(const Eigen::Vector3d& centre_W, double radius, int subdivisions = 2);

  /// The face whose spherical triangle contains the direction (exact: sign tests of the three
  /// edge planes); -1 for a zero direction.
  int faceOf(const Eigen::Vector3d& direction) const;
  /// Files a node by its GCP position; returns the face, or -1 if it lies outside the radius.
  int file(int node, const Eigen::Vector3d& p_WG);
  /// Draws a node for a grasp attempt (and removes it): up to `probes` random non-empty faces
  /// are drawn, the least used wins (a face never used wins at once), its use count goes up and
  /// one of its nodes is drawn uniformly. -1 if no face has nodes.
  int draw(std::mt19937_64& rng, int probes = 30);
  /// The learning draw: with probability `floor` the draw above (so every face keeps being
  /// tried); otherwise, of up to `probes` random non-empty faces, the one whose rate drawn from
  /// its Beta(rewards + 1, attempts - rewards + 1) posterior is highest (Thompson sampling; the
  /// rewards are record()'s, a fractional reward a fractional success). A face never tried
  /// draws from Beta(1, 1), uniform: it competes with the best faces' rates until its own
  /// outcomes say otherwise. The drawn face's use count goes up as in draw(); record() then
  /// files the outcome. -1 if no face has nodes.
  int drawLearned(std::mt19937_64& rng, double floor = 0.1, int probes = 30);
  /// What an attempt from a node of `face` came to: `reward` in [0, 1] (how close its grasp came
  /// to being accepted), `success` (it was a candidate: force closure, or the lift criterion's
  /// pass) and, for a failure, `blocked` (an obstacle on the straight way to the object).
  void record(int face, double reward, bool success, bool blocked = false);
  /// The face a node was filed under (-1 if it never was).
  int faceOfNode(int node) const;

  /// Per face: attempts recorded, of them successes, of the failures the blocked ones.
  const std::vector<int>& attemptCounts() const { return attempts_; }
  const std::vector<int>& successCounts() const { return successes_; }
  const std::vector<int>& blockedCounts() const { return blocked_; }

  int faceCount() const { return static_cast<int>(sphere_.faces.size()); }
  /// Nodes ever filed per face (the paper's Fig. 4b).
  const std::vector<int>& filedCounts() const { return filed_; }
  /// How often each face was drawn.
  const std::vector<int>& useCounts() const { return used_; }
  const GeodesicSphere& sphere() const { return sphere_; }
  const Eigen::Vector3d& centre() const { return centre_; }
  double radius() const { return radius_; }
  int activeFaces() const { return static_cast<int>(active_.size()); }

 private:
  GeodesicSphere sphere_;
  Eigen::Vector3d centre_;
  double radius_;
  std::vector<std::vector<int>> nodes_;  // per face: nodes not yet drawn
  std::vector<int> filed_, used_;
  std::vector<int> attempts_, successes_, blocked_;
  std::vector<double> reward_;           // per face: the sum of recorded rewards
  std::vector<int> face_of_node_;        // node -> face (-1: not filed)
  /// Takes a node from `face` (uniformly among its nodes), its use count up; the face leaves the
  /// active list when it has no nodes left.
  int takeNode(int face, std::mt19937_64& rng);
  std::vector<int> active_;              // faces with nodes left
  std::vector<int> active_pos_;          // face -> index in active_ (-1 if absent)
};

}  // namespace graspsim
