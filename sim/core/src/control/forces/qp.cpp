// The QP force distribution (control/forces/qp.py), on OSQP's C library (third_party/osqp).
#include "control/forces/qp.hpp"

#include <osqp.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include "common/errors.hpp"

namespace stickinsect {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Python's repr of a float: the shortest round-trip digits, exponent form outside [1e-4, 1e16).
std::string py_float(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::scientific).ptr;
  const std::string sci(buf, end);  // [-]d[.ddd]e(+|-)XX, as Python writes exponents
  const auto e = sci.find('e');
  const int exponent = std::stoi(sci.substr(e + 1));
  if (exponent < -4 || exponent >= 16) return sci;
  const bool negative = sci[0] == '-';
  std::string digits;
  for (std::size_t k = negative ? 1 : 0; k < e; ++k)
    if (sci[k] != '.') digits += sci[k];
  std::string out;
  if (exponent < 0) {
    out = "0." + std::string(-exponent - 1, '0') + digits;
  } else if (digits.size() <= static_cast<std::size_t>(exponent) + 1) {
    out = digits + std::string(exponent + 1 - digits.size(), '0') + ".0";
  } else {
    out = digits.substr(0, exponent + 1) + "." + digits.substr(exponent + 1);
  }
  return negative ? "-" + out : out;
}

std::string py_optional(const std::optional<double>& v) { return v ? py_float(*v) : "None"; }

std::string py_string(const std::string& s) { return "'" + s + "'"; }

/// numpy's tolist() repr of a row-major matrix (nested lists).
template <typename M>
std::string py_nested(const M& m) {
  std::string out = "[";
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    out += r ? ", [" : "[";
    for (Eigen::Index c = 0; c < m.cols(); ++c) out += (c ? ", " : "") + py_float(m(r, c));
    out += "]";
  }
  return out + "]";
}

std::string py_vector(const Vector6& v) {
  std::string out = "[";
  for (int k = 0; k < 6; ++k) out += (k ? ", " : "") + py_float(v[k]);
  return out + "]";
}

std::string py_mask(const Mask& mask) {
  std::string out = "[";
  for (std::size_t k = 0; k < mask.size(); ++k) out += std::string(k ? ", " : "") + (mask[k] ? "True" : "False");
  return out + "]";
}

std::string py_weights(const std::array<double, 6>& w) {
  std::string out = "(";
  for (int k = 0; k < 6; ++k) out += (k ? ", " : "") + py_float(w[k]);
  return out + ")";
}

bool positive_or_none(const std::optional<double>& v) { return !v || (std::isfinite(*v) && *v > 0.0); }

/// wrench.wrench_residual: ||[sum f - f^B; (sum p x f - tau^B) / l]|| in N, in numpy's order
/// (forces.sum(axis=0) row by row, the torques as dot products over the feet).
double wrench_residual(const FootMatrix& feet, const FootMatrix& forces, const Vector6& wrench, double length_scale) {
  const Eigen::Index n = feet.rows();
  Vector6 error;
  for (int a = 0; a < 3; ++a) {
    double sum = forces(0, a);
    for (Eigen::Index k = 1; k < n; ++k) sum += forces(k, a);
    error[a] = sum;
  }
  double yfz = 0.0, zfy = 0.0, zfx = 0.0, xfz = 0.0, xfy = 0.0, yfx = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    yfz += feet(k, 1) * forces(k, 2);
    zfy += feet(k, 2) * forces(k, 1);
    zfx += feet(k, 2) * forces(k, 0);
    xfz += feet(k, 0) * forces(k, 2);
    xfy += feet(k, 0) * forces(k, 1);
    yfx += feet(k, 1) * forces(k, 0);
  }
  error[3] = yfz - zfy;
  error[4] = zfx - xfz;
  error[5] = xfy - yfx;
  error -= wrench;
  for (int a = 3; a < 6; ++a) error[a] /= length_scale;
  double squares = 0.0;
  for (int a = 0; a < 6; ++a) squares += error[a] * error[a];
  return std::sqrt(squares);
}

/// P = weighted grasp + eps I and q = -(weighted scaled_wrench) of _scaled_problem, rounded as
/// numpy's products (OpenBLAS) round them: P by a fused multiply-add per term, k = 0..5 in order,
/// which gives its P bit for bit (the tests check it, and OSQP's iterates follow from it); q as
/// its dgemv_n on the column-major ``weighted``: rows in blocks of four take columns 0-3 as one
/// fused chain and columns 4-5 as a second (a5 x5 first), then add; the last 3N mod 4 rows are one
/// chain, except for one foot (3 rows, leading dimension 3), whose loop takes the columns in pairs.
/// Only explicit std::fma and plain products: cloned for CPUs with FMA (std::fma inline) and
/// without (a libm call), with equal results.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
__attribute__((target_clones("fma", "default")))
#endif
void gram_products(const Matrix& weighted, const Matrix& grasp, const Vector6& scaled_wrench, Matrix& P, Vector& q,
                   double regularisation) {
  const int n = static_cast<int>(weighted.rows());
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      double sum = 0.0;
      for (int k = 0; k < 6; ++k) {
        const double a = weighted(i, k), b = grasp(k, j);
        if (a != 0.0 && b != 0.0) sum = std::fma(a, b, sum);  // a zero term leaves the sum as it is
      }
      P(i, j) = sum;
    }
  }
  for (int i = 0; i < n; ++i) P(i, i) += regularisation;
  const double* x = scaled_wrench.data();
  const int blocked = n & ~3;
  for (int i = 0; i < n; ++i) {
    const double a[6] = {weighted(i, 0), weighted(i, 1), weighted(i, 2),
                         weighted(i, 3), weighted(i, 4), weighted(i, 5)};
    double sum;
    if (i < blocked) {
      double head = a[0] * x[0];
      head = std::fma(a[1], x[1], head);
      head = std::fma(a[2], x[2], head);
      head = std::fma(a[3], x[3], head);
      const double tail = std::fma(a[4], x[4], a[5] * x[5]);
      sum = head + tail;
    } else if (n == 3) {
      sum = (0.0 + std::fma(a[0], x[0], a[1] * x[1])) + std::fma(a[2], x[2], a[3] * x[3]);
      sum = std::fma(a[4], x[4], sum);
      sum = std::fma(a[5], x[5], sum);
    } else {
      sum = 0.0;
      for (int k = 0; k < 6; ++k) sum = std::fma(a[k], x[k], sum);
    }
    q[i] = -sum;
  }
}

}  // namespace

// ---------------------------------------------------------------------------------- settings

void QpSettings::validate() const {
  if (!positive_or_none(mu)) throw InvalidInputError("mu must be positive or None, got " + py_optional(mu));
  if (!positive_or_none(max_normal_force))
    throw InvalidInputError("max_normal_force must be positive or None, got " + py_optional(max_normal_force));
  bool any_positive = false, bad = false;
  for (double w : wrench_weights) {
    if (!std::isfinite(w) || w < 0.0) bad = true;
    if (w > 0.0) any_positive = true;
  }
  if (bad || !any_positive)
    throw InvalidInputError("wrench_weights must be 6 non-negative numbers, not all zero; got " +
                            py_weights(wrench_weights));
  if (!(std::isfinite(force_regularisation) && force_regularisation > 0.0))
    throw InvalidInputError("force_regularisation must be positive, got " + py_float(force_regularisation));
  if (!(std::isfinite(length_scale) && length_scale > 0.0))
    throw InvalidInputError("length_scale must be a positive length in m, got " + py_float(length_scale));
  if (!positive_or_none(force_scale))
    throw InvalidInputError("force_scale must be positive or None, got " + py_optional(force_scale));
  if (backend != "osqp" && backend != "qpsolvers")
    throw InvalidInputError("backend must be one of ('osqp', 'qpsolvers'), got " + py_string(backend));
  if (!(max_iter >= 1)) throw InvalidInputError("max_iter must be >= 1, got " + std::to_string(max_iter));
  // Not in the reference: the core solves through a persistent OSQP workspace only.
  if (backend != "osqp")
    throw InvalidInputError("the compiled core's QP distributor has only the 'osqp' backend, got " +
                            py_string(backend));
}

std::string QpSettings::repr() const {
  return "QPSettings(mu=" + py_optional(mu) + ", max_normal_force=" + py_optional(max_normal_force) +
         ", wrench_weights=" + py_weights(wrench_weights) + ", force_regularisation=" + py_float(force_regularisation) +
         ", length_scale=" + py_float(length_scale) + ", force_scale=" + py_optional(force_scale) +
         ", backend=" + py_string(backend) + ", eps_abs=" + py_float(eps_abs) + ", eps_rel=" + py_float(eps_rel) +
         ", max_iter=" + std::to_string(max_iter) + ", polishing=" + (polishing ? "True" : "False") + ")";
}

// ---------------------------------------------------------------------------------- OSQP state

struct QpDistributor::Osqp {
  OSQPSolver* solver = nullptr;
  OSQPSettings settings{};
  std::vector<OSQPInt> P_i, P_p, A_i, A_p;
  std::vector<OSQPFloat> P_x, A_x;
  ~Osqp() {
    if (solver) osqp_cleanup(solver);
  }
};

QpDistributor::QpDistributor(int n_feet, const QpSettings& settings) : n_feet_(n_feet), settings_(settings) {
  if (!(n_feet >= 1)) throw InvalidInputError("n_feet must be >= 1, got " + std::to_string(n_feet));
  settings_.validate();
  const int n = 3 * n_feet_;
  for (int k = 0; k < 6; ++k) weights_sq_[k] = settings_.wrench_weights[k] * settings_.wrench_weights[k];
  grasp_ = Matrix::Zero(6, n);
  weighted_ = Matrix::Zero(n, 6);
  P_ = Matrix::Zero(n, n);
  q_ = Vector::Zero(n);
  x_ = Vector::Zero(n);
  rhs_ = Vector::Zero(n);
  previous_ = Vector::Zero(n);
  previous_dual_ = Vector::Zero(8 * n_feet_);
  llt_ = Eigen::LLT<Matrix, Eigen::Upper>(n);
  lower_ = Vector::Zero(8 * n_feet_);
  upper_ = Vector::Zero(8 * n_feet_);
  ground_frame_.setIdentity();

  // The fixed CSC patterns (_setup_osqp, _constraint_matrix), built once.
  osqp_ = std::make_unique<Osqp>();
  Osqp& o = *osqp_;
  o.P_p.assign(1, 0);
  for (int c = 0; c < n; ++c) {  // the upper triangle, column by column
    for (int r = 0; r <= c; ++r) o.P_i.push_back(r);
    o.P_p.push_back(static_cast<OSQPInt>(o.P_i.size()));
  }
  o.P_x.assign(o.P_i.size(), 0.0);
  const int N = n_feet_;
  o.A_p.assign(1, 0);
  for (int c = 0; c < n; ++c) {  // per column: the box row, foot i's normal row, its 4 friction rows
    const int i = c / 3;
    o.A_i.push_back(c);
    o.A_i.push_back(3 * N + i);
    for (int k = 0; k < 4; ++k) o.A_i.push_back(4 * N + 4 * i + k);
    o.A_p.push_back(static_cast<OSQPInt>(o.A_i.size()));
  }
  o.A_x.assign(o.A_i.size(), 0.0);
  osqp_set_default_settings(&o.settings);
  o.settings.verbose = 0;
  o.settings.eps_abs = settings_.eps_abs;
  o.settings.eps_rel = settings_.eps_rel;
  o.settings.max_iter = settings_.max_iter;
  o.settings.polishing = settings_.polishing ? 1 : 0;
  o.settings.warm_starting = 1;
}

QpDistributor::~QpDistributor() = default;

void QpDistributor::reset() {
  previous_.setZero();
  has_previous_dual_ = false;
  if (osqp_->solver) {
    osqp_cleanup(osqp_->solver);
    osqp_->solver = nullptr;
  }
}

std::optional<Vector> QpDistributor::previous_dual() const {
  if (!has_previous_dual_) return std::nullopt;
  return previous_dual_;
}

// ---------------------------------------------------------------------------------- checks

void QpDistributor::check(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench,
                          const Matrix3& frame) const {
  const Eigen::Index N = feet.rows();
  if (in_contact.size() != static_cast<std::size_t>(N))
    throw InvalidInputError("in_contact must have shape (" + std::to_string(N) + ",) to match feet, got (" +
                            std::to_string(in_contact.size()) + ",)");
  if (!(feet.allFinite() && wrench.allFinite()))
    throw NonFiniteError("feet or wrench hold non-finite values: feet " + py_nested(feet) + ", wrench " +
                         py_vector(wrench));
  if (N != n_feet_)
    throw InvalidInputError("this distributor was built for " + std::to_string(n_feet_) + " feet, got " +
                            std::to_string(N));
  // wrench.check_ground_frame: R^T R = I to atol 1e-8 (rtol 1e-5 on the diagonal), in its order.
  const double a = frame(0, 0), b = frame(0, 1), c = frame(0, 2), d = frame(1, 0), e = frame(1, 1), f = frame(1, 2),
               g = frame(2, 0), h = frame(2, 1), i = frame(2, 2);
  const double diagonal[3] = {a * a + d * d + g * g - 1.0, b * b + e * e + h * h - 1.0, c * c + f * f + i * i - 1.0};
  const double off_diagonal[3] = {a * b + d * e + g * h, a * c + d * f + g * i, b * c + e * f + h * i};
  bool ok = true;
  for (int k = 0; k < 3; ++k) ok = ok && std::abs(diagonal[k]) <= 1e-8 + 1e-5 && std::abs(off_diagonal[k]) <= 1e-8;
  if (!ok)
    throw InvalidInputError("ground_frame must be a finite rotation matrix (orthonormal), got " + py_nested(frame));
}

// ---------------------------------------------------------------------------------- distribute

Distribution QpDistributor::distribute(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench,
                                       const Matrix3& ground_frame) {
  check(feet, in_contact, wrench, ground_frame);
  return distribute_checked(feet, in_contact, wrench, ground_frame, true);
}

Distribution QpDistributor::distribute_with_solver(const FootMatrix& feet, const Mask& in_contact,
                                                   const Vector6& wrench, const Matrix3& ground_frame) {
  check(feet, in_contact, wrench, ground_frame);
  return distribute_checked(feet, in_contact, wrench, ground_frame, false);
}

Distribution QpDistributor::no_contact(const FootMatrix& feet, const Vector6& wrench) {
  previous_.setZero();
  Distribution out;
  out.forces = FootMatrix::Zero(n_feet_, 3);
  out.dropped_mask.assign(n_feet_, false);
  out.residual = wrench_residual(feet, out.forces, wrench, settings_.length_scale);
  out.method = "qp";
  return out;
}

Distribution QpDistributor::distribute_checked(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench,
                                               const Matrix3& frame, bool closed_form) {
  bool any = false;
  for (bool c : in_contact) any = any || c;
  if (!any) return no_contact(feet, wrench);
  scaled_problem(feet, in_contact, wrench);
  if (closed_form && unconstrained_optimum(in_contact, frame)) {
    previous_dual_.setZero();  // no constraint active: zero multipliers
    has_previous_dual_ = true;
    status_ = "solved";
    iterations_ = 0;  // 0 iterations: closed form
    polish_status_ = 0;
    return result(feet, in_contact, wrench, frame);
  }
  compute_bounds(in_contact);
  solve_osqp(frame);
  ++solves_;
  if (status_ == "solved inaccurate") ++inaccurate_solves_;
  if (status_ != "solved" && status_ != "solved inaccurate") {
    previous_.setZero();
    fail(feet, in_contact, wrench);
  }
  return result(feet, in_contact, wrench, frame);
}

void QpDistributor::fail(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench) const {
  throw SolverError("force-distribution QP not solved (OSQP status " + py_string(status_) + " after " +
                    std::to_string(iterations_) + " iterations); feet " + py_nested(feet) + ", in_contact " +
                    py_mask(in_contact) + ", wrench " + py_vector(wrench) + ", settings " + settings_.repr());
}

/// _scaled_problem: P (both triangles, as numpy's product gives them), q and the force scale of
/// the QP over all feet, in forces over the force scale.
void QpDistributor::scaled_problem(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench) {
  const double ell = settings_.length_scale;
  Vector6 scaled_wrench = wrench;
  for (int a = 3; a < 6; ++a) scaled_wrench[a] /= ell;
  if (settings_.force_scale) {
    force_scale_ = *settings_.force_scale;
  } else {
    force_scale_ = scaled_wrench.cwiseAbs().maxCoeff();
    if (force_scale_ == 0.0) force_scale_ = 1.0;
  }
  for (int a = 0; a < 6; ++a) scaled_wrench[a] /= force_scale_;
  // fill_grasp on feet / l (4.7), zero columns for the feet in the air.
  for (int k = 0; k < n_feet_; ++k) {
    auto block = grasp_.middleCols<3>(3 * k);
    if (!in_contact[k]) {
      block.setZero();
      continue;
    }
    const double x = feet(k, 0) / ell, y = feet(k, 1) / ell, z = feet(k, 2) / ell;
    block.topRows<3>().setIdentity();
    block.bottomRows<3>() << 0.0, -z, y, z, 0.0, -x, -y, x, 0.0;
  }
  const int n = 3 * n_feet_;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 6; ++k) weighted_(i, k) = grasp_(k, i) * weights_sq_[k];
  gram_products(weighted_, grasp_, scaled_wrench, P_, q_, settings_.force_regularisation);
}

/// _unconstrained_optimum: the minimiser of the objective without its inequalities (one Cholesky
/// solve of P x = -q; P is positive definite by the regularisation), if it meets them; a feasible
/// unconstrained minimiser of a strictly convex objective is the QP's optimum, exactly. Feet in
/// the air have rows of P that are the regularisation alone and zero q: they get x = 0.
bool QpDistributor::unconstrained_optimum(const Mask& in_contact, const Matrix3& frame) {
  llt_.compute(P_);
  if (llt_.info() != Eigen::Success) return false;
  rhs_ = -q_;
  x_ = llt_.solve(rhs_);
  const Vector3 normal = frame.col(2);
  double min_normal = kInf, max_normal = -kInf;
  const auto& mu = settings_.mu;
  bool friction_ok = true;
  for (int k = 0; k < n_feet_; ++k) {
    if (!in_contact[k]) continue;
    const double f0 = x_[3 * k], f1 = x_[3 * k + 1], f2 = x_[3 * k + 2];
    const double nf = f0 * normal[0] + f1 * normal[1] + f2 * normal[2];
    min_normal = std::min(min_normal, nf);
    max_normal = std::max(max_normal, nf);
    if (mu) {  // pyramid: |t_k . f| <= mu n . f
      const double t1 = std::abs(f0 * frame(0, 0) + f1 * frame(1, 0) + f2 * frame(2, 0));
      const double t2 = std::abs(f0 * frame(0, 1) + f1 * frame(1, 1) + f2 * frame(2, 1));
      if (t1 > *mu * nf || t2 > *mu * nf) friction_ok = false;
    }
  }
  if (min_normal < 0.0) return false;
  if (settings_.max_normal_force && max_normal > *settings_.max_normal_force / force_scale_) return false;
  return friction_ok;
}

/// _compute_bounds, clipped to +-OSQP_INFTY as the osqp wrapper does: rows box (3N; a foot in
/// the air is boxed to zero), normals (N; 0 <= n . f <= f_max / F), friction (4N; >= 0 with mu).
void QpDistributor::compute_bounds(const Mask& in_contact) {
  const int N = n_feet_;
  const double infinity = OSQP_INFTY;
  for (int k = 0; k < N; ++k)
    for (int a = 0; a < 3; ++a) {
      lower_[3 * k + a] = in_contact[k] ? -infinity : 0.0;
      upper_[3 * k + a] = in_contact[k] ? infinity : 0.0;
    }
  const double normal_upper =
      settings_.max_normal_force ? std::min(*settings_.max_normal_force / force_scale_, infinity) : infinity;
  for (int k = 0; k < N; ++k) {
    lower_[3 * N + k] = 0.0;
    upper_[3 * N + k] = normal_upper;
  }
  for (int r = 4 * N; r < 8 * N; ++r) {
    lower_[r] = settings_.mu ? 0.0 : -infinity;
    upper_[r] = infinity;
  }
}

/// _dense_constraints at the fixed pattern: per column of foot i, component j: 1 (box),
/// n_j (normal), mu n_j - t1_j, mu n_j + t1_j, mu n_j - t2_j, mu n_j + t2_j (friction; mu = 1
/// without a pyramid, those rows then unbounded).
void QpDistributor::fill_constraint_values(const Matrix3& frame) {
  const double mu = settings_.mu ? *settings_.mu : 1.0;
  auto& A_x = osqp_->A_x;
  for (int c = 0; c < 3 * n_feet_; ++c) {
    const int j = c % 3;
    const double n = frame(j, 2), t1 = frame(j, 0), t2 = frame(j, 1);
    double* v = &A_x[6 * c];
    v[0] = 1.0;
    v[1] = n;
    v[2] = mu * n - t1;
    v[3] = mu * n + t1;
    v[4] = mu * n - t2;
    v[5] = mu * n + t2;
  }
}

void QpDistributor::setup_osqp(const Matrix3& frame) {
  Osqp& o = *osqp_;
  const OSQPInt n = 3 * n_feet_, m = 8 * n_feet_;
  fill_constraint_values(frame);
  OSQPCscMatrix P{n, n, o.P_p.data(), o.P_i.data(), o.P_x.data(), static_cast<OSQPInt>(o.P_x.size()), -1, 0};
  OSQPCscMatrix A{m, n, o.A_p.data(), o.A_i.data(), o.A_x.data(), static_cast<OSQPInt>(o.A_x.size()), -1, 0};
  const OSQPInt flag = osqp_setup(&o.solver, &P, q_.data(), &A, lower_.data(), upper_.data(), m, n, &o.settings);
  if (flag != 0) {
    if (o.solver) osqp_cleanup(o.solver);
    o.solver = nullptr;
    throw SolverError("OSQP setup of the force-distribution QP failed (OSQP error " + std::to_string(flag) + ")");
  }
  ground_frame_ = frame;
}

/// _solve_osqp: set up on first use, else update q, the bounds (always: OSQP's bound update also
/// resets its rho vector), P and, when the ground frame changed, A; warm-start from the last
/// answer (and its multipliers, if any) and solve.
void QpDistributor::solve_osqp(const Matrix3& frame) {
  Osqp& o = *osqp_;
  const int n = 3 * n_feet_;
  for (int c = 0, idx = 0; c < n; ++c)
    for (int r = 0; r <= c; ++r) o.P_x[idx++] = P_(r, c);
  if (!o.solver) {
    setup_osqp(frame);
  } else {
    osqp_update_data_vec(o.solver, q_.data(), lower_.data(), upper_.data());
    const bool frame_changed = frame != ground_frame_;
    if (frame_changed) {
      fill_constraint_values(frame);
      ground_frame_ = frame;
    }
    osqp_update_data_mat(o.solver, o.P_x.data(), OSQP_NULL, static_cast<OSQPInt>(o.P_x.size()),
                         frame_changed ? o.A_x.data() : OSQP_NULL, OSQP_NULL,
                         frame_changed ? static_cast<OSQPInt>(o.A_x.size()) : 0);
  }
  osqp_warm_start(o.solver, previous_.data(), has_previous_dual_ ? previous_dual_.data() : OSQP_NULL);
  osqp_solve(o.solver);
  status_ = o.solver->info->status;
  iterations_ = static_cast<int>(o.solver->info->iter);
  polish_status_ = static_cast<int>(o.solver->info->status_polish);
  const OSQPFloat* x = o.solver->solution->x;
  bool finite = true;
  for (int i = 0; i < n; ++i) finite = finite && std::isfinite(x[i]);
  if ((status_ != "solved" && status_ != "solved inaccurate") || !finite) {
    has_previous_dual_ = false;
    x_.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  std::memcpy(previous_dual_.data(), o.solver->solution->y, sizeof(double) * 8 * n_feet_);
  has_previous_dual_ = true;
  std::memcpy(x_.data(), x, sizeof(double) * n);
}

/// _result: the distribution of the scaled solution x_, which becomes the next warm start; what
/// is left of a negative normal force (below OSQP's tolerance) is removed.
Distribution QpDistributor::result(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench,
                                   const Matrix3& frame) {
  previous_ = x_;
  Distribution out;
  out.forces.resize(n_feet_, 3);
  const Vector3 normal = frame.col(2);
  for (int k = 0; k < n_feet_; ++k) {
    if (!in_contact[k]) {
      out.forces.row(k).setZero();
      continue;
    }
    for (int a = 0; a < 3; ++a) out.forces(k, a) = x_[3 * k + a] * force_scale_;
    const double nf = out.forces(k, 0) * normal[0] + out.forces(k, 1) * normal[1] + out.forces(k, 2) * normal[2];
    if (nf < 0.0)
      for (int a = 0; a < 3; ++a) out.forces(k, a) -= nf * normal[a];
  }
  out.legs_dropped = 0;
  out.dropped_mask.assign(n_feet_, false);
  out.residual = wrench_residual(feet, out.forces, wrench, settings_.length_scale);
  out.method = "qp";
  out.status = status_;
  out.iterations = iterations_;
  return out;
}

}  // namespace stickinsect
