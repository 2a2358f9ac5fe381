#include "grasp/grasp_force_lp.h"

#include <glpk.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>

#include "core/error.h"

namespace graspsim {

namespace {

// GLPK's environment (terminal flag, memory) lives in thread-local storage when GLPK was built
// with it (Debian's is); then each thread that solves gets its own, silenced on first use and
// freed when the thread ends (GLPK asks every thread to call glp_free_env before it terminates,
// or its environment leaks). No GLPK object outlives a solveGraspForces call, so freeing at thread
// exit destroys nothing of ours.
struct GlpkThreadEnvironment {
  GlpkThreadEnvironment() { glp_term_out(GLP_OFF); }
  ~GlpkThreadEnvironment() { glp_free_env(); }
};

bool glpkHasThreadLocalEnvironment() {
  static const bool tls = [] {
    const char* v = glp_config("TLS");
    return v != nullptr && *v != '\0';
  }();
  return tls;
}

/// A GLPK build without thread-local storage shares one environment: serialise every call (and
/// never free it, other users may hold objects in it).
std::mutex& sharedEnvironmentMutex() {
  static std::mutex m;
  return m;
}

struct ProblemDeleter {
  void operator()(glp_prob* p) const { glp_delete_prob(p); }
};

bool finite3(const Eigen::Vector3d& v) { return v.allFinite(); }

/// One column of the LPs: a unit of normal force at one contact, pushing along a pyramid edge or
/// (soft-finger contacts) straight in with the largest twist about the normal.
struct Generator {
  int contact = 0;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< on the object, N per unit weight
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  ///< about problem.com, N m per unit weight
  Eigen::VectorXd joint;                             ///< d_j tau_j / tau_max_j per unit weight
};

/// The columns of every contact, contact by contact: the m pyramid edges, then for a contact
/// with torsion k > 0 the pure push -n with the twist +k n and with -k n. The convex hull of
/// these is |f_t| / mu + |tau_n| / k <= f_n (inside the pyramid): an inscribed, conservative
/// linearisation of the soft-finger limit surface.
std::vector<Generator> generators(const GraspForceProblem& pr) {
  const int nj = static_cast<int>(pr.joints.size());
  std::vector<Generator> out;
  for (int c = 0; c < static_cast<int>(pr.contacts.size()); ++c) {
    const ForceContact& fc = pr.contacts[c];
    const Eigen::Vector3d r = fc.contact.p - pr.com;
    auto add = [&](const Eigen::Vector3d& e, const Eigen::Vector3d& twist) {
      Generator g;
      g.contact = c;
      g.force = e;
      g.torque = r.cross(e) + twist;
      g.joint = Eigen::VectorXd::Zero(nj);
      // tau_j = J_cj . f + A_cj . twist: per unit weight, in units of the joint's grip, signed so
      // that + is closing. A joint listed twice for one contact adds up.
      for (const auto& [j, Jcol] : fc.jacobian) g.joint[j] += pr.joints[j].direction * Jcol.dot(e) / pr.joints[j].max_effort;
      for (const auto& [j, Acol] : fc.angular_jacobian)
        g.joint[j] += pr.joints[j].direction * Acol.dot(twist) / pr.joints[j].max_effort;
      out.push_back(std::move(g));
    };
    const Eigen::Matrix3Xd edges = pyramidEdges(fc.contact, pr.pyramid);
    for (int k = 0; k < edges.cols(); ++k) add(edges.col(k), Eigen::Vector3d::Zero());
    if (fc.torsion > 0.0) {
      const Eigen::Vector3d n = fc.contact.n.normalized();
      add(-n, fc.torsion * n);
      add(-n, -fc.torsion * n);
    }
  }
  return out;
}

GraspForceResult solveLocked(const GraspForceProblem& pr, const std::vector<Wrench>& wrenches) {
  GraspForceResult out;
  out.margins.assign(wrenches.size(), 0.0);
  if (wrenches.empty()) return out;

  const int nc = static_cast<int>(pr.contacts.size());
  const int nj = static_cast<int>(pr.joints.size());
  // The columns, kept to turn the weights back into forces.
  const std::vector<Generator> gen = generators(pr);
  const int n_lambda = static_cast<int>(gen.size());
  const int eta_col = n_lambda + 1;  // GLPK indices are 1-based
  const bool symmetric = pr.bound == TorqueBound::kSymmetric;

  std::unique_ptr<glp_prob, ProblemDeleter> P(glp_create_prob());
  glp_prob* lp = P.get();
  glp_set_obj_dir(lp, GLP_MIN);
  glp_add_rows(lp, 6 + 2 * nj);
  glp_add_cols(lp, eta_col);
  for (int j = 1; j <= n_lambda; ++j) glp_set_col_bnds(lp, j, GLP_LO, 0.0, 0.0);
  glp_set_col_bnds(lp, eta_col, GLP_LO, 0.0, 0.0);
  glp_set_obj_coef(lp, eta_col, 1.0);
  // Row 6 + 2j + 1: d tau_j / tau_max >= 0 (kSymmetric: + eta >= 0); row 6 + 2j + 2: d tau_j / tau_max - eta <= 0.
  for (int j = 0; j < nj; ++j) {
    glp_set_row_bnds(lp, 7 + 2 * j, GLP_LO, 0.0, 0.0);
    glp_set_row_bnds(lp, 8 + 2 * j, GLP_UP, 0.0, 0.0);
  }

  // The sparse matrix, 1-based triplets (index 0 unused, GLPK's convention).
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  auto put = [&](int row, int col, double v) {
    // Exact zeros (and round-off dust) only: they would add nothing but conditioning trouble.
    if (std::abs(v) <= 1e-14) return;
    ia.push_back(row);
    ja.push_back(col);
    ar.push_back(v);
  };
  for (int g = 0; g < n_lambda; ++g) {
    const int col = 1 + g;
    for (int i = 0; i < 3; ++i) put(1 + i, col, gen[g].force[i]);
    for (int i = 0; i < 3; ++i) put(4 + i, col, gen[g].torque[i]);
    for (int j = 0; j < nj; ++j) {
      put(7 + 2 * j, col, gen[g].joint[j]);
      put(8 + 2 * j, col, gen[g].joint[j]);
    }
  }
  for (int j = 0; j < nj; ++j) {
    if (symmetric) put(7 + 2 * j, eta_col, 1.0);
    put(8 + 2 * j, eta_col, -1.0);
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  // Forces in N and torques in N m mix with joint rows in units of the grip: let GLPK equilibrate.
  glp_scale_prob(lp, GLP_SF_AUTO);
  glp_adv_basis(lp, 0);

  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  // Only the right-hand side changes between wrenches: the last optimal basis stays dual
  // feasible (same objective, same matrix), so the dual simplex starts from it.
  parm.meth = GLP_DUALP;
  parm.presolve = GLP_OFF;  // the presolver would discard the basis we reuse
  // A bound on the pivots, so that a stalling simplex cannot hang the planner (seen: GLPK's dual
  // simplex cycling on a degenerate Panda-like pinch). An optimum takes a few dozen pivots; the
  // bound is a count, not a time, so the same grasp gets the same answer on any machine.
  const int pivots = 50 * (glp_get_num_rows(lp) + glp_get_num_cols(lp));
  parm.it_lim = pivots;
  glp_smcp fallback = parm;  // from a fresh basis with the primal simplex
  fallback.meth = GLP_PRIMAL;

  double worst = kMaxLiftMargin + 1.0;
  std::vector<double> lambda, lambda_worst;
  for (std::size_t w = 0; w < wrenches.size(); ++w) {
    const Wrench& W = wrenches[w];
    double margin = 0.0;
    lambda.clear();
    if (W.isZero(0.0)) {
      margin = kMaxLiftMargin;  // nothing to resist
    } else if (nc > 0) {
      for (int i = 0; i < 6; ++i) glp_set_row_bnds(lp, 1 + i, GLP_FX, -W[i], -W[i]);
      parm.it_lim = glp_get_it_cnt(lp) + pivots;  // GLPK counts pivots over the problem's life
      int ret = glp_simplex(lp, &parm);
      if (ret == GLP_EBADB || ret == GLP_ESING || ret == GLP_ECOND || ret == GLP_EITLIM) {
        // The reused basis went bad numerically, or the dual simplex stalled: start this wrench
        // from a fresh basis with the primal simplex.
        glp_adv_basis(lp, 0);
        fallback.it_lim = glp_get_it_cnt(lp) + pivots;
        ret = glp_simplex(lp, &fallback);
        if (ret == GLP_EITLIM) ++out.stalled;  // counted, and this wrench is not held (margin 0)
      }
      if (ret == 0 && glp_get_status(lp) == GLP_OPT) {
        const double eta = glp_get_obj_val(lp);
        margin = eta > 1.0 / kMaxLiftMargin ? 1.0 / eta : kMaxLiftMargin;
        lambda.resize(n_lambda);
        for (int j = 0; j < n_lambda; ++j) lambda[j] = glp_get_col_prim(lp, 1 + j);
      }
      // else: no contact forces in the cones balance W at any grip (GLP_NOFEAS), margin 0.
    }
    out.margins[w] = margin;
    if (margin < worst) {
      worst = margin;
      out.worst = static_cast<int>(w);
      lambda_worst = margin < kMaxLiftMargin ? lambda : std::vector<double>{};
    }
  }
  out.simplex_iterations = glp_get_it_cnt(lp);
  out.margin = worst;
  if (!lambda_worst.empty()) {
    out.forces.assign(nc, Eigen::Vector3d::Zero());
    for (int g = 0; g < n_lambda; ++g) out.forces[gen[g].contact] += std::max(0.0, lambda_worst[g]) * gen[g].force;
  }
  return out;
}

SqueezeResult squeezeLocked(const GraspForceProblem& pr, double max_contact_force) {
  SqueezeResult out;
  const int nc = static_cast<int>(pr.contacts.size());
  const int nj = static_cast<int>(pr.joints.size());
  out.torques.assign(nj, 0.0);
  out.forces.assign(nc, Eigen::Vector3d::Zero());
  if (nc < 2) return out;
  const std::vector<Generator> gen = generators(pr);
  const int n_lambda = static_cast<int>(gen.size());

  std::unique_ptr<glp_prob, ProblemDeleter> P(glp_create_prob());
  glp_prob* lp = P.get();
  glp_set_obj_dir(lp, GLP_MAX);
  // Rows: 6 balance, nj torque (in units of the grip: [0, 1]), nc contact force.
  glp_add_rows(lp, 6 + nj + nc);
  glp_add_cols(lp, n_lambda);
  for (int i = 1; i <= 6; ++i) glp_set_row_bnds(lp, i, GLP_FX, 0.0, 0.0);
  for (int j = 0; j < nj; ++j) glp_set_row_bnds(lp, 7 + j, GLP_DB, 0.0, 1.0);
  for (int c = 0; c < nc; ++c) glp_set_row_bnds(lp, 7 + nj + c, GLP_UP, 0.0, max_contact_force);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  auto put = [&](int row, int col, double v) {
    if (std::abs(v) <= 1e-14) return;
    ia.push_back(row);
    ja.push_back(col);
    ar.push_back(v);
  };
  for (int g = 0; g < n_lambda; ++g) {
    const int col = 1 + g;
    glp_set_col_bnds(lp, col, GLP_LO, 0.0, 0.0);
    // Each column has unit normal part, so its weight is its normal force.
    glp_set_obj_coef(lp, col, 1.0);
    for (int i = 0; i < 3; ++i) put(1 + i, col, gen[g].force[i]);
    for (int i = 0; i < 3; ++i) put(4 + i, col, gen[g].torque[i]);
    for (int j = 0; j < nj; ++j) put(7 + j, col, gen[g].joint[j]);
    put(7 + nj + gen[g].contact, col, 1.0);
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_scale_prob(lp, GLP_SF_AUTO);
  glp_adv_basis(lp, 0);
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.meth = GLP_PRIMAL;
  // The same pivot bound as solveLocked's, for the same reason (a count, not a time).
  parm.it_lim = 50 * (glp_get_num_rows(lp) + glp_get_num_cols(lp));
  if (glp_simplex(lp, &parm) != 0 || glp_get_status(lp) != GLP_OPT) return out;
  out.normal_force = glp_get_obj_val(lp);
  if (!(out.normal_force > 1e-9)) return out;
  out.found = true;
  for (int j = 0; j < nj; ++j) out.torques[j] = std::clamp(glp_get_row_prim(lp, 7 + j), 0.0, 1.0) * pr.joints[j].max_effort;
  for (int g = 0; g < n_lambda; ++g) out.forces[gen[g].contact] += std::max(0.0, glp_get_col_prim(lp, 1 + g)) * gen[g].force;
  return out;
}

}  // namespace

void validateGraspForceProblem(const GraspForceProblem& pr, const std::vector<Wrench>& wrenches) {
  validateFrictionPyramid(pr.pyramid);
  if (!finite3(pr.com)) throw Error("grasp force problem", "com: not finite");
  for (std::size_t j = 0; j < pr.joints.size(); ++j) {
    const ForceJoint& fj = pr.joints[j];
    const std::string f = "joints[" + std::to_string(j) + "] (" + fj.name + ")";
    if (!(std::isfinite(fj.max_effort) && fj.max_effort > 0.0)) throw Error("grasp force problem", f + ".max_effort: must be finite and > 0");
    if (fj.direction != 1.0 && fj.direction != -1.0) throw Error("grasp force problem", f + ".direction: must be 1 or -1");
  }
  for (std::size_t c = 0; c < pr.contacts.size(); ++c) {
    const ForceContact& fc = pr.contacts[c];
    const std::string f = "contacts[" + std::to_string(c) + "]";
    if (!isValidContact(fc.contact) || !fc.contact.t.allFinite())
      throw Error("grasp force problem", f + ": non-finite value or zero-length normal");
    for (const auto* columns : {&fc.jacobian, &fc.angular_jacobian})
      for (const auto& [j, col] : *columns) {
        const std::string name = columns == &fc.jacobian ? ".jacobian" : ".angular_jacobian";
        if (j < 0 || j >= static_cast<int>(pr.joints.size()))
          throw Error("grasp force problem", f + name + ": joint index " + std::to_string(j) + " out of range");
        if (!finite3(col)) throw Error("grasp force problem", f + name + ": not finite");
      }
    if (!(std::isfinite(fc.torsion) && fc.torsion >= 0.0)) throw Error("grasp force problem", f + ".torsion: must be finite and >= 0");
  }
  for (std::size_t w = 0; w < wrenches.size(); ++w)
    if (!wrenches[w].allFinite()) throw Error("grasp force problem", "wrenches[" + std::to_string(w) + "]: not finite");
}

GraspForceResult solveGraspForces(const GraspForceProblem& problem, const std::vector<Wrench>& wrenches) {
  validateGraspForceProblem(problem, wrenches);
  if (glpkHasThreadLocalEnvironment()) {
    static thread_local GlpkThreadEnvironment environment;
    (void)environment;
    return solveLocked(problem, wrenches);
  }
  const std::lock_guard<std::mutex> lock(sharedEnvironmentMutex());
  glp_term_out(GLP_OFF);
  return solveLocked(problem, wrenches);
}

SqueezeResult balancedSqueeze(const GraspForceProblem& problem, double max_contact_force) {
  validateGraspForceProblem(problem, {});
  if (!(std::isfinite(max_contact_force) && max_contact_force > 0.0))
    throw Error("grasp force problem", "max_contact_force: must be finite and > 0");
  if (glpkHasThreadLocalEnvironment()) {
    static thread_local GlpkThreadEnvironment environment;
    (void)environment;
    return squeezeLocked(problem, max_contact_force);
  }
  const std::lock_guard<std::mutex> lock(sharedEnvironmentMutex());
  glp_term_out(GLP_OFF);
  return squeezeLocked(problem, max_contact_force);
}

}  // namespace graspsim
