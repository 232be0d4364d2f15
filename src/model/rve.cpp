#include "rve.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "error.hpp"

namespace fibnet {

Rve::Rve(const Network& net, const FibreLaw& fibre, const MatrixLaw& matrix, int axis)
    : net_(net), fibre_(fibre), matrix_(matrix), axis_(axis) {
  coord_.resize(net.nodes());
  pinned_.resize(net.nodes());
  for (int i = 0; i < net.nodes(); ++i) pinned_[i] = net.boundary(i) || (net.periodic && i == 0);
  terms_ = net.periodic ? 8 : 6;
  for (int f = 0; f < net.size() && net.periodic; ++f)
    if ((net.fibres[f].a == 0) != (net.fibres[f].b == 0)) node0_fibres_.push_back(f);  // (node 0 to its own image: no net force)
  int interior = 0;
  for (int i = 0; i < net.nodes(); ++i) {
    if (!pinned_[i]) {
      for (int c = 0; c < 3; ++c) coord_[i][c] = {3 * interior + c, 1.0};
      ++interior;
    }
  }
  n_ = 3 * interior + 2;
  const int l2 = n_ - 2, l3 = n_ - 1;
  for (int i = 0; i < net.nodes(); ++i)
    if (pinned_[i]) {
      coord_[i][axis_] = {-1, net.X[i][axis_]};
      coord_[i][free_axis(0)] = {l2, net.X[i][free_axis(0)]};
      coord_[i][free_axis(1)] = {l3, net.X[i][free_axis(1)]};
    }
  unknown_axis_.resize(static_cast<size_t>(n_));
  for (int i = 0; i < net.nodes(); ++i)
    for (int c = 0; c < 3; ++c)
      if (!pinned_[i]) unknown_axis_[static_cast<size_t>(coord_[i][c].dof)] = c;
  unknown_axis_[static_cast<size_t>(l2)] = free_axis(0), unknown_axis_[static_cast<size_t>(l3)] = free_axis(1);
  // Each fibre's terms, made once: the pattern, the slots and every evaluation read them.
  terms_of_.resize(static_cast<size_t>(net.size()) * terms_);
  for (int f = 0; f < net.size(); ++f)
    for (int r = 0; r < terms_; ++r) terms_of_[static_cast<size_t>(f) * terms_ + r] = make_term(f, r);
  build_pattern();
  build_slots();
}

Rve::Coord Rve::make_term(int f, int r) const {
  const auto& fb = net_.fibres[f];
  if (r < 6) return coord_[r < 3 ? fb.a : fb.b][r % 3];
  // A periodic fibre's F S along a free axis: lambda_k S_k (in periods a_k), the stretch's dof
  // times the shift.
  const int k = free_axis(r - 6), S = net_.shift[f][k];
  return S ? Coord{n_ - 8 + r, S * net_.period[k]} : Coord{-1, 0.0};
}

// The pattern: every (dof_r, dof_s) a fibre couples, Psi's block, and the whole diagonal,
// counted, filled and sorted column by column into compressed storage: a list of triplets
// would take several times the memory, and a one-solve process pays for fresh memory in page
// faults.
void Rve::build_pattern() {
  const int l2 = n_ - 2, l3 = n_ - 1;
  auto for_each_pair = [&](auto&& visit) {  // every (row, col) of the lower triangle, with repeats
    for (int f = 0; f < net_.size(); ++f)
      for (int r = 0; r < terms_; ++r)
        for (int s = 0; s < terms_; ++s)
          if (fibre_dof(f, r) >= 0 && fibre_dof(f, s) >= 0 && fibre_dof(f, r) >= fibre_dof(f, s)) visit(fibre_dof(f, r), fibre_dof(f, s));
    for (int i = 0; i < n_; ++i) visit(i, i);
    visit(l3, l2);
  };
  std::vector<int> start(n_ + 1, 0);
  for_each_pair([&](int, int col) { ++start[col + 1]; });
  for (int j = 0; j < n_; ++j) start[j + 1] += start[j];
  std::vector<int> rows(start[n_]), fill(start.begin(), start.end() - 1);
  for_each_pair([&](int row, int col) { rows[fill[col]++] = row; });
  std::vector<int> outer(n_ + 1, 0), inner;
  inner.reserve(rows.size());
  for (int j = 0; j < n_; ++j) {
    std::sort(rows.begin() + start[j], rows.begin() + start[j + 1]);
    std::unique_copy(rows.begin() + start[j], rows.begin() + start[j + 1], std::back_inserter(inner));
    outer[j + 1] = static_cast<int>(inner.size());
  }
  std::vector<double> zeros(inner.size(), 0.0);
  pattern_ = Eigen::Map<const SparseMatrix>(n_, n_, static_cast<Eigen::Index>(inner.size()), outer.data(), inner.data(), zeros.data());
}

// Where each fibre's 6x6 block, the diagonal and Psi's block land among the pattern's values,
// found once so that assembly adds without searching.
void Rve::build_slots() {
  const int l2 = n_ - 2, l3 = n_ - 1;
  auto slot = [&](int row, int col) {
    const int* begin = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[col];
    const int* end = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[col + 1];
    return static_cast<int>(std::lower_bound(begin, end, row) - pattern_.innerIndexPtr());
  };
  const int T = terms_;
  slot_.resize(static_cast<size_t>(net_.size()) * T * T);
  l0_.resize(net_.size());
  for (int f = 0; f < net_.size(); ++f) {
    l0_[f] = net_.rest_length(f);
    for (int r = 0; r < T; ++r)
      for (int s = 0; s < T; ++s) {
        const int dr = fibre_dof(f, r), ds = fibre_dof(f, s);
        slot_[(static_cast<size_t>(f) * T + r) * T + s] = dr >= 0 && ds >= 0 && dr >= ds ? slot(dr, ds) : -1;
      }
  }
  diag_slot_.resize(n_);
  for (int i = 0; i < n_; ++i) diag_slot_[i] = slot(i, i);
  matrix_slot_ = {slot(l2, l2), slot(l3, l2), slot(l3, l3)};
}

Eigen::VectorXd Rve::affine_state(double l1, double l2, double l3) const {
  Eigen::VectorXd q(n_);
  Eigen::Vector3d l;
  l[axis_] = l1, l[free_axis(0)] = l2, l[free_axis(1)] = l3;
  for (int i = 0; i < net_.nodes(); ++i)
    if (!pinned_[i])
      for (int c = 0; c < 3; ++c) q[coord_[i][c].dof] = l[c] * net_.X[i][c];
  q[n_ - 2] = l2, q[n_ - 1] = l3;
  return q;
}

Eigen::VectorXd Rve::state(const std::vector<Eigen::Vector3d>& x, const Eigen::Vector3d& lambda, const std::string& source) const {
  if (static_cast<int>(x.size()) != net_.nodes())
    throw InputError(source + ": has " + std::to_string(x.size()) + " nodes, the network " + std::to_string(net_.nodes()));
  Eigen::VectorXd q(n_);
  for (int i = 0; i < net_.nodes(); ++i)
    for (int c = 0; c < 3; ++c) {
      if (coord_[i][c].dof >= 0 && !pinned_[i]) {
        q[coord_[i][c].dof] = x[i][c];
      } else if (std::abs(x[i][c] - lambda[c] * net_.X[i][c]) > 1e-9 * (1 + std::abs(x[i][c]))) {
        throw InputError(source + ": node " + std::to_string(i) + (net_.periodic ? " is the periodic network's fixed node" : " is a boundary node of the network") +
                         ", and not where its stretches put it: not a state of this network");
      }
    }
  q[n_ - 2] = lambda[free_axis(0)], q[n_ - 1] = lambda[free_axis(1)];
  return q;
}

Eigen::VectorXd Rve::length_scale() const {
  Eigen::VectorXd h = Eigen::VectorXd::Constant(n_, std::numeric_limits<double>::infinity());
  for (int f = 0; f < net_.size(); ++f)
    for (int end : {net_.fibres[f].a, net_.fibres[f].b})
      if (!pinned_[end])
        for (int c = 0; c < 3; ++c) h[coord_[end][c].dof] = std::min(h[coord_[end][c].dof], l0_[f]);
  h[n_ - 2] = h[n_ - 1] = 0;
  return h;
}

void Rve::rescale(Eigen::VectorXd& q, double from, double to) const {
  for (int i = 0; i < net_.nodes(); ++i)
    if (!pinned_[i]) q[coord_[i][axis_].dof] *= to / from;
}

std::vector<Eigen::Vector3d> Rve::positions(const Eigen::VectorXd& q, double l1) const {
  std::vector<Eigen::Vector3d> x(net_.nodes());
  for (int i = 0; i < net_.nodes(); ++i)
    for (int c = 0; c < 3; ++c) x[i][c] = coordinate(coord_[i][c], q, l1);
  return x;
}

std::vector<FibreState> Rve::fibres(const Eigen::VectorXd& q, double l1) const {
  const auto x = positions(q, l1);
  const Eigen::Vector3d l = stretches(q, l1);
  std::vector<FibreState> out(net_.size());
  for (int f = 0; f < net_.size(); ++f) {
    const Eigen::Vector3d d = net_.vector(f, x, l);
    auto& s = out[f];
    s.length = d.norm();
    s.stretch = s.length / l0_[f];
    s.force = fibre_.force(s.stretch);
    s.direction = d / s.length;
  }
  return out;
}

double Rve::evaluate(const Eigen::VectorXd& q, double l1, Eigen::VectorXd* grad, SparseMatrix* hess, SparseMatrix* convex) const {
  const Eigen::Vector3d l = stretches(q, l1);
  double E = matrix_.energy(l);
  if (!std::isfinite(E)) return std::numeric_limits<double>::infinity();
  if (grad) grad->setZero(n_);
  auto values = [&](SparseMatrix* m) -> double* {  // m's values, zeroed, in the pattern
    if (!m) return nullptr;
    if (m->nonZeros() != pattern_.nonZeros()) *m = pattern_;
    std::fill(m->valuePtr(), m->valuePtr() + m->nonZeros(), 0.0);
    return m->valuePtr();
  };
  double* H = values(hess);
  double* Hp = values(convex);
  const auto x = positions(q, l1);
  for (int f = 0; f < net_.size(); ++f) {
    const Eigen::Vector3d d = net_.vector(f, x, l);
    const double len = d.norm(), lam = len / l0_[f];
    E += l0_[f] * fibre_.energy(lam);
    if (!grad && !H && !Hp) continue;
    const double F = fibre_.force(lam);
    const Eigen::Vector3d n = d / len;
    // Term r of d (axis ax[r]): a's coordinates (sign -), b's and a periodic fibre's lambda S (+).
    const int T = terms_;
    Coord c[8];
    int ax[8];
    for (int r = 0; r < T; ++r) c[r] = term(f, r), ax[r] = r < 6 ? r % 3 : free_axis(r - 6);
    if (grad)
      for (int r = 0; r < T; ++r)
        if (c[r].dof >= 0) (*grad)[c[r].dof] += c[r].coeff * (r < 3 ? -F : F) * n[ax[r]];
    // Kb = (dF/dl) n n^T + (F / l)(I - n n^T); its convex part keeps the transverse (geometric)
    // term only in tension, F+ = max(F, 0): a compressed fibre's -|F| / l is what makes H
    // indefinite, and dF/dl >= 0 always (Eq. 1, and its compressive fraction c >= 0), so each
    // fibre's block of H+ is PSD.
    auto add = [&](double* M, double transverse) {
      Eigen::Matrix3d Kb = (fibre_.stiffness(lam) / l0_[f] - transverse / len) * n * n.transpose();
      Kb.diagonal().array() += transverse / len;
      const int* slots = &slot_[static_cast<size_t>(f) * T * T];
      for (int r = 0; r < T; ++r)
        for (int s = 0; s < T; ++s)
          if (int k = slots[T * r + s]; k >= 0) M[k] += c[r].coeff * c[s].coeff * ((r < 3) == (s < 3) ? 1 : -1) * Kb(ax[r], ax[s]);
    };
    if (H) add(H, F);
    if (Hp) add(Hp, std::max(F, 0.0));
  }
  if (!std::isfinite(E)) return std::numeric_limits<double>::infinity();
  if (grad) {
    const Eigen::Vector3d g = matrix_.gradient(l);
    (*grad)[n_ - 2] += g[free_axis(0)], (*grad)[n_ - 1] += g[free_axis(1)];
  }
  if (H || Hp) {
    const Eigen::Matrix3d h = matrix_.hessian(l);
    const int b = free_axis(0), c = free_axis(1);
    Eigen::Matrix2d m;
    m << h(b, b), h(c, b), h(c, b), h(c, c);
    if (H) H[matrix_slot_[0]] += m(0, 0), H[matrix_slot_[1]] += m(1, 0), H[matrix_slot_[2]] += m(1, 1);
    if (Hp) {  // Psi's block is PSD for nu_m >= 0; where it is not, its projection onto the PSD cone
      Eigen::Matrix2d p = m;
      if (const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> e(m); e.eigenvalues().minCoeff() < 0)
        p = e.eigenvectors() * e.eigenvalues().cwiseMax(0.0).asDiagonal() * e.eigenvectors().transpose();
      Hp[matrix_slot_[0]] += p(0, 0), Hp[matrix_slot_[1]] += p(1, 0), Hp[matrix_slot_[2]] += p(1, 1);
    }
  }
  return E;
}

double Rve::energy_change(const Eigen::VectorXd& q, const Eigen::VectorXd& q2, double l1) const {
  const Eigen::Vector3d la = stretches(q, l1), lb = stretches(q2, l1);
  if (!std::isfinite(matrix_.energy(lb))) return std::numeric_limits<double>::infinity();
  const auto xa = positions(q, l1), xb = positions(q2, l1);
  double dE = 0;
  for (int f = 0; f < net_.size(); ++f) {
    const double a = net_.vector(f, xa, la).norm() / l0_[f], b = net_.vector(f, xb, lb).norm() / l0_[f];
    dE += l0_[f] * fibre_.energy_difference(a, b);
  }
  // Psi(lb) - Psi(la) = int_0^1 grad Psi(la + t d) . d dt, by the 3-point Gauss rule when the
  // step is short (Psi is smooth), else directly.
  const Eigen::Vector3d d = lb - la;
  if (d.cwiseAbs().maxCoeff() > 1e-3) return dE + matrix_.energy(lb) - matrix_.energy(la);
  const double x[3] = {0.1127016653792583, 0.5, 0.8872983346207417}, w[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
  for (int i = 0; i < 3; ++i) dE += w[i] * matrix_.gradient(la + x[i] * d).dot(d);
  if (!std::isfinite(dE)) return std::numeric_limits<double>::infinity();
  return dE;
}

Rve::Residual Rve::residual(const Eigen::VectorXd& q, double l1, const Eigen::VectorXd& grad) const {
  Residual r;
  r.force = n_ > 2 ? grad.head(n_ - 2).cwiseAbs().maxCoeff() : 0.0;
  const Eigen::Vector3d l = stretches(q, l1);
  const double J = l.prod();
  r.stress = std::max(std::abs(grad[n_ - 2] * l[free_axis(0)] / J),   // |sigma^tot_22|
                      std::abs(grad[n_ - 1] * l[free_axis(1)] / J));  // |sigma^tot_33|
  // A periodic network's pinned node 0: its force is minus the others' sum, which the free
  // nodes' residuals alone bound only N times over; it is checked as theirs are.
  if (net_.periodic) {
    Eigen::Vector3d f0 = Eigen::Vector3d::Zero();
    for (int f : node0_fibres_) {
      const auto& fb = net_.fibres[f];
      Eigen::Vector3d xa, xb;
      for (int c = 0; c < 3; ++c) xa[c] = coordinate(coord_[fb.a][c], q, l1), xb[c] = coordinate(coord_[fb.b][c], q, l1);
      const Eigen::Vector3d d = xb - xa + l.cwiseProduct(net_.period).cwiseProduct(net_.shift[f].cast<double>());
      const double len = d.norm();
      f0 += (fb.a == 0 ? -1.0 : 1.0) * fibre_.force(len / l0_[f]) * d / len;  // dU/dx_0
    }
    r.force = std::max(r.force, f0.cwiseAbs().maxCoeff());
  }
  return r;
}

Rve::ResidualScale Rve::residual_scale(const Eigen::VectorXd& q, double l1) const {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const auto x = positions(q, l1);
  const Eigen::Vector3d l = stretches(q, l1);
  // A fibre's force error, e_f = eps (|x_a| + |x_b|) k_f, adds up at each of its nodes, and
  // over the boundary fibres in the lateral stresses (lever arm |X| <= 1/2, times lambda / J).
  std::vector<double> node(net_.nodes(), 0.0);
  double lateral = 0, crossing = 0, pull = 0;  // pull: dE/dlambda_1 at fixed q
  Eigen::Vector3d pulls = Eigen::Vector3d::Zero();  // the fibres' dE/dlambda_k at fixed q, per axis k
  ResidualScale r;
  for (int f = 0; f < net_.size(); ++f) {
    const int ia = net_.fibres[f].a, ib = net_.fibres[f].b;
    const Eigen::Vector3d &a = x[ia], &b = x[ib], d = net_.vector(f, x, l);
    const double length = d.norm(), lambda = length / l0_[f], signed_force = fibre_.force(lambda);
    const double F = std::abs(signed_force), xab = a.cwiseAbs().maxCoeff() + b.cwiseAbs().maxCoeff();
    const double e = eps * (xab * fibre_.stiffness(lambda) / l0_[f] + F);
    r.max_force = std::max(r.max_force, F);
    node[ia] += e, node[ib] += e;
    // (in the lateral stresses a boundary fibre's lever arm is |X| <= 1/2, a crossing fibre's S = 1)
    const bool crosses = net_.periodic && !net_.shift[f].isZero();
    if (crosses) crossing += e;
    else if (pinned_[ia] || pinned_[ib]) lateral += e;
    r.energy_noise += F * xab;
    // dU/dx_b = F n = -dU/dx_a; a pinned node's loaded coordinate is lambda_1 X, and a periodic
    // fibre's crossing adds lambda_1 S_1.
    for (int k = 0; k < 3; ++k) {
      const double arm = (pinned_[ib] ? net_.X[ib][k] : 0.0) - (pinned_[ia] ? net_.X[ia][k] : 0.0) + (crosses ? net_.shift[f][k] * net_.period[k] : 0);
      pulls[k] += arm * signed_force * d[k] / length;
    }
  }
  pull = pulls[axis_];
  double worst = 0;
  for (int i = 0; i < net_.nodes(); ++i)
    if (!pinned_[i]) worst = std::max(worst, node[i]);
  worst = std::max(worst, (0.5 * lateral + crossing) * l.maxCoeff() / l.prod());
  r.floor = 2 * worst + 100 * eps * matrix_.G * (1 + 2 * std::abs(matrix_.beta));
  const double psi = matrix_.energy(l);
  r.energy_noise = 2 * eps * r.energy_noise + 4 * eps * (std::isfinite(psi) ? std::abs(psi) : 0.0);
  r.load = std::abs(l1 / l.prod() * (pull + matrix_.gradient(l)[axis_]));
  // What the free faces balance: the network's lateral stresses, (lambda_k / J) dE_fibres/dlambda_k,
  // and the matrix's, Eq. 3 (at equilibrium equal and opposite).
  const Eigen::Vector3d nfm = matrix_.cauchy(l);
  for (int k : {free_axis(0), free_axis(1)})
    r.lateral_stress = std::max({r.lateral_stress, std::abs(l[k] / l.prod() * pulls[k]), std::abs(nfm[k])});
  return r;
}

}  // namespace fibnet
