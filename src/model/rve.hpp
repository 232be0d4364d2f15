// The RVE problem (doc/model.md 6, Fig. 2): energy, gradient and exact sparse Hessian.
//
// Unknowns q = (x of every interior node, lambda_2, lambda_3); lambda_1 is applied. (The loaded
// axis may be any of the three, the other two then being free; the paper's is axis 1.) Boundary
// nodes move affinely with the faces, x = diag(lambda_1, lambda_2, lambda_3) X, so every node
// coordinate is linear in q: x = P q + c. The energy, in natural units (doc/model.md 3, V0 = 1), is
//   E(q) = sum_f l0_f u(l_f / l0_f) + Psi(lambda_1, lambda_2, lambda_3)
// and, because x is linear in q, its Hessian is P^T K P with K the fibres' Hessians in node
// coordinates, K_f = [[Kb, -Kb], [-Kb, Kb]],
//   Kb = (dF/dl) n n^T + (F / l) (I - n n^T),
// plus Psi's 2x2 block in (lambda_2, lambda_3). dE/dx = 0 is the interior force balance and
// dE/dlambda_k = V sigma^tot_kk / lambda_k (k = 2, 3), so a stationary point of E has free
// lateral faces. The Hessian's pattern is fixed; assembly writes into precomputed slots of it.
//
// A periodic network (network.hpp; doc/model.md 6, "Periodic boundaries") has no faces: every
// node is an unknown, x = F X + w with w periodic, and a fibre's vector is
// d = x_b - x_a + F S (S its shift in periods of the unit box), linear in (x, lambda_2,
// lambda_3) as before, with the crossing fibres' lambda_k S_k as two more terms. A rigid
// translation of every node costs nothing: node 0 is pinned at F X_0, which leaves E and its
// stationary points otherwise unchanged. At equilibrium every node's force vanishes (node 0's
// as the sum of the others', by the translation invariance), so dE/dlambda_k
// = sum_f F_f n_fk S_k + dPsi/dlambda_k = V sigma^tot_kk / lambda_k still, sigma^col being the
// virial sum over every fibre (stress.hpp).
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "fibre_law.hpp"
#include "matrix_law.hpp"
#include "network.hpp"

namespace fibnet {

using SparseMatrix = Eigen::SparseMatrix<double>;  // lower triangle of the symmetric Hessian

struct FibreState {
  double length, stretch, force;  // l, lambda_f = l / l0, F (natural units)
  Eigen::Vector3d direction;      // n, from a to b
};

class Rve {
 public:
  // matrix.G in natural units (stress E_f A / s^2).
  // axis: the loaded axis, 0, 1 or 2; the stretches of the other two are the last two unknowns.
  Rve(const Network& net, const FibreLaw& fibre, const MatrixLaw& matrix, int axis = 0);

  int dofs() const { return n_; }
  const Network& network() const { return net_; }
  const FibreLaw& fibre_law() const { return fibre_; }
  const MatrixLaw& matrix_law() const { return matrix_; }

  int axis() const { return axis_; }
  // The free axes, in order: their stretches are q[dofs() - 2] and q[dofs() - 1].
  int free_axis(int k) const { return (axis_ + 1 + k) % 3; }
  // The state with every node affine: l1 along the loaded axis, l2 and l3 along the free ones.
  Eigen::VectorXd affine_state(double l1, double l2, double l3) const;
  // (lambda_1, lambda_2, lambda_3) in the axes of the RVE, l1 being the loaded axis' stretch.
  Eigen::Vector3d stretches(const Eigen::VectorXd& q, double l1) const {
    Eigen::Vector3d l;
    l[axis_] = l1, l[free_axis(0)] = q[n_ - 2], l[free_axis(1)] = q[n_ - 1];
    return l;
  }
  // The unknowns of a state given by every node's position and the stretches of the RVE's
  // axes (a State file of this network, doc/model.md 6); throws InputError (naming source) if
  // the positions are not this network's: a count that differs, or boundary nodes off the
  // faces those stretches place (relative 1e-9).
  Eigen::VectorXd state(const std::vector<Eigen::Vector3d>& x, const Eigen::Vector3d& lambda, const std::string& source) const;
  // Per unknown, the length over which it may move without turning a fibre inside out: for an
  // interior node's coordinates the shortest rest length of its fibres, for the lateral
  // stretches 0 (fn-solve --perturb scales its random displacements by it).
  Eigen::VectorXd length_scale() const;
  // Map a state at l1 = from to l1 = to, moving interior nodes affinely along the loaded axis.
  void rescale(Eigen::VectorXd& q, double from, double to) const;

  std::vector<Eigen::Vector3d> positions(const Eigen::VectorXd& q, double l1) const;
  std::vector<FibreState> fibres(const Eigen::VectorXd& q, double l1) const;

  // E(q); fills the gradient and the Hessian (in the fixed pattern) when asked, and the
  // Hessian's convex part H+ (the same pattern): H less the compressed fibres' negative
  // transverse stiffness F / l, with Psi's block projected onto the PSD cone where it is not
  // (nu_m < 0), so PSD by construction (the matrix of a step that no factorisation fails,
  // newton.hpp). +inf if the state is inadmissible (lambda_2 or lambda_3 <= 0) or a fibre energy
  // overflows.
  double evaluate(const Eigen::VectorXd& q, double l1, Eigen::VectorXd* grad, SparseMatrix* hess, SparseMatrix* convex = nullptr) const;
  double energy(const Eigen::VectorXd& q, double l1) const { return evaluate(q, l1, nullptr, nullptr); }
  // E(q') - E(q), accurate relative to itself: a sum of per-fibre energy differences
  // (FibreLaw::energy_difference) and the matrix's, integrated along the straight path in
  // (lambda_2, lambda_3). +inf if q' is inadmissible.
  double energy_change(const Eigen::VectorXd& q, const Eigen::VectorXd& q2, double l1) const;

  // The equilibrium residual in natural units, in its two parts, each judged against what it
  // balances (newton.hpp): the largest interior force component (of a periodic network, every
  // node's, the pinned one's too), and the larger lateral stress |sigma^tot_22|, |sigma^tot_33|
  // (the free faces).
  struct Residual {
    double force = 0, stress = 0;
    double max() const { return std::max(force, stress); }
  };
  Residual residual(const Eigen::VectorXd& q, double l1, const Eigen::VectorXd& grad) const;

  // What residual() can resolve at q. A node's position is known only to eps |x|, so a fibre
  // a-b of rest length l0 and stiffness k = F'(lambda) / l0 carries a force error of up to
  //   e_f = eps ((|x_a| + |x_b|) k_f + |F_f|),
  // these add up at a node (and over the boundary fibres in the lateral stresses), and the
  // matrix stress errs by ~ eps G (1 + 2 beta): no state has a residual reliably below
  //   floor = 2 max(max_node sum_{f at node} e_f, lateral sum) + 100 eps G (1 + 2 beta).
  // A network whose fibre lengths span 1e8 (a fibre of 1e-9 next to ones of 0.1) has a floor
  // near 1e-7, far above the default tolerance. Also the largest fibre force, to which the
  // tolerance is relative when it exceeds E_f A.
  // The same position errors make energy_change() uncertain by up to
  //   energy_noise = 2 eps sum_f |F_f| (|x_a| + |x_b|) + 4 eps |Psi|,
  // below which a change in E says nothing about whether a step descends.
  // And the load: |sigma^tot| along the loaded axis, the stress the applied stretch produces
  // at q, = (lambda_1 / J) |dE/dlambda_1| (the derivative at fixed q: the boundary nodes' pull
  // on the loaded faces, and the matrix's), against which the solver judges the residual at
  // small strains (newton.hpp). And the lateral stresses that the free faces balance: the
  // larger, over the free axes, of the network's |sigma^col_kk| and the matrix's |sigma^nfm_kk|
  // (equal at equilibrium), the scale of the residual's stress part whatever the fibres carry
  // along the loaded axis.
  struct ResidualScale {
    double max_force = 0, floor = 0, energy_noise = 0, load = 0, lateral_stress = 0;
  };
  ResidualScale residual_scale(const Eigen::VectorXd& q, double l1) const;

  const SparseMatrix& pattern() const { return pattern_; }
  const std::vector<int>& diagonal_slots() const { return diag_slot_; }
  // The axis along which each unknown moves (0, 1, 2): an interior node's three coordinates in
  // order, then the two stretches' free axes. A systems multigrid coarsens each axis apart
  // (preconditioner.hpp).
  const std::vector<int>& unknown_axes() const { return unknown_axis_; }

 private:
  struct Coord {  // one node coordinate as a function of q
    int dof;      // -1: fixed, = l1 * coeff (the 1-coordinate of a boundary node)
    double coeff;
  };
  double coordinate(const Coord& c, const Eigen::VectorXd& q, double l1) const {
    return c.dof < 0 ? l1 * c.coeff : c.coeff * q[c.dof];
  }
  // Term r of fibre f's vector d: r < 6 coordinate r % 3 of its end r / 3; r = 6, 7 (periodic
  // networks) lambda_k S_k along the free axis k = free_axis(r - 6), whose dof is that stretch.
  Coord term(int f, int r) const { return terms_of_[static_cast<size_t>(f) * terms_ + r]; }
  Coord make_term(int f, int r) const;  // (into terms_of_, once)
  int fibre_dof(int f, int r) const { return term(f, r).dof; }  // -1: fixed
  void build_pattern();
  void build_slots();

  Network net_;
  FibreLaw fibre_;
  MatrixLaw matrix_;
  int axis_ = 0;
  int n_ = 0;
  std::vector<std::array<Coord, 3>> coord_;  // per node
  std::vector<int> unknown_axis_;  // (unknown_axes)
  std::vector<char> pinned_;  // boundary nodes; of a periodic network, node 0 (x = F X)
  int terms_ = 6;             // per fibre: 6, and 8 for a periodic network (term())
  std::vector<Coord> terms_of_;  // fibre f's term r at f * terms_ + r
  std::vector<int> node0_fibres_;  // a periodic network's fibres at its pinned node
  std::vector<double> l0_;
  SparseMatrix pattern_;
  std::vector<int> slot_;  // per fibre: (r, s) of its terms_ x terms_ block -> value slot
  std::vector<int> diag_slot_;
  std::array<int, 3> matrix_slot_;  // (l2,l2), (l3,l2), (l3,l3)
};

}  // namespace fibnet
