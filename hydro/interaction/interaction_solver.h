#ifndef FLAPFARM_HYDRO_INTERACTION_INTERACTION_SOLVER_H_
#define FLAPFARM_HYDRO_INTERACTION_INTERACTION_SOLVER_H_

// The interaction theory of Kagemoto & Yue (1986, J. Fluid Mech. 166, "Interactions among
// multiple three-dimensional bodies in water waves: an exact algebraic method"): an array of
// bodies, each known only by its isolated characteristics (body_characteristics.h), solved
// exactly up to the truncation of the partial-wave expansions. Body j scatters
//   A_j = B_j (a_j^ambient + sum_{i != j} T_ji A_i)
// where B_j is its DTM turned into the global frame, a_j^ambient the incident plane wave's
// regular coefficients about X_j (Jacobi-Anger: e^{-i k r cos(t - beta)} = sum_n (-i)^n J_n(kr)
// e^{i n (t - beta)}), and T_ji the Graf translation (graf.h) of body i's outgoing waves into
// regular waves about X_j. One dense linear system in the A_j holds every heading (diffraction)
// and every body's modes (radiation, where the body has radiation characteristics: then its
// own radiated waves R_k replace the ambient wave). Forces are F_j times the total incident
// coefficients of body j in its own frame; radiation adds the isolated body's own
// -(i omega A + B).
//
// The expansions hold outside each body's circumscribing circle, and Graf's theorem for r_j <
// |X_j - X_i|: layouts whose circles overlap (|X_i - X_j| <= r_i + r_j) are refused with an
// InputError, never solved wrong.
//
// Templated on the real scalar T of the positions and orientations (double, or ceres::Jet for
// exact derivatives; include opt/jet_traits.h for Jets). The characteristics are plain doubles.
// The system's value part is factorised once in double (Eigen's partial-pivoting LU); with
// derivatives, they come from implicit differentiation with the same factors, M dA = d(rhs) -
// dM A, the translations' derivatives entering through their analytic double gradients
// (TranslationMatrixGradient). Cost: O((bodies x D)^3) for the LU, D = (2N + 1)(M + 1)
// (BENCHMARKS.md).
// Thread safety: pure functions; no shared state.

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "base/check.h"
#include "base/error.h"
#include "hydro/dynamics/complex_dense.h"
#include "hydro/interaction/body_characteristics.h"
#include "hydro/interaction/graf.h"
#include "hydro/interaction/partial_waves.h"
#include "hydro/waves/environment.h"

namespace flapfarm::hydro {

// One body of a layout: which characteristics, where, and which way its x axis points.
template <typename T>
struct ArrayBody {
  int type = 0;            // index into the characteristics
  T x = T(0.0);            // [m] centre of its circumscribing circle
  T y = T(0.0);            // [m]
  T orientation = T(0.0);  // [rad] body x axis from global +x, counter-clockwise
};

template <typename T>
struct ArraySolution {
  // Per body: F_b x H excitation per unit wave amplitude, rows the body's force_names (in its
  // own frame), columns the headings [N/m, N m/m].
  std::vector<DenseMatrix<Complex<T>>> excitation;
  // Per body: D x H outgoing coefficients about its centre in the global frame [m^2/s per m].
  std::vector<DenseMatrix<Complex<T>>> scattered;
  // Radiation over the degrees of freedom of the bodies that have radiation characteristics,
  // body after body (dof_offset[b]; -1 for a fixed body): the force on dof p per unit velocity
  // of dof q is -(i omega A_pq + B_pq); added_mass = -Im / omega, damping = -Re.
  std::vector<int> dof_offset;
  DenseMatrix<Complex<T>> radiation_force;
};

// Checks a layout against its characteristics: every type in range, one partial-wave basis for
// all (same omega, depth, truncation), and no two circumscribing circles overlapping. Throws
// InputError naming the bodies, their distance and radii.
void CheckArrayLayout(const std::vector<BodyCharacteristics>& types,
                      const std::vector<int>& body_types, const std::vector<double>& x,
                      const std::vector<double>& y);

namespace interaction_internal {

template <typename T>
Complex<T> Promote(const std::complex<double>& z) {
  return Complex<T>(T(z.real()), T(z.imag()));
}

}  // namespace interaction_internal

// Solves the layout `bodies` (types index `types`) for the plane-wave headings [rad] and, for
// the bodies with radiation characteristics, every mode. Throws InputError (CheckArrayLayout)
// for a bad layout. Returns false (solution unspecified) when the interaction system is
// singular or not finite.
namespace interaction_internal {

// What the steps of SolveArray share about one layout. Borrows types and bodies.
template <typename T>
struct Layout {
  const std::vector<BodyCharacteristics>& types;
  const std::vector<ArrayBody<T>>& bodies;
  const PartialWaveBasis& basis;
  std::vector<std::vector<Complex<T>>> turn;         // per body: e^{i n psi_j}, n = -N..N
  std::vector<DenseMatrix<Complex<T>>> translation;  // [j * count + i]: T_ji, receiving j
  Eigen::VectorXd scale;                             // unknowns: |S_mn(k_m r_j)|
  std::vector<int> dof_offset;                       // per body, -1 for a fixed body
  int dofs = 0;
};

template <typename T>
std::complex<double> ValueOfComplex(const Complex<T>& z) {
  return {ValueOf(z.re), ValueOf(z.im)};
}
template <typename T>
Eigen::MatrixXcd ToEigen(const DenseMatrix<Complex<T>>& t) {
  Eigen::MatrixXcd out(t.rows, t.cols);
  for (int r = 0; r < t.rows; ++r) {
    for (int c = 0; c < t.cols; ++c) out(r, c) = ValueOfComplex(t(r, c));
  }
  return out;
}

// Orientation factors, translations, scales of the unknowns and the degrees of freedom.
template <typename T>
void PrepareLayout(Layout<T>* l) {
  using std::cos;
  using std::sin;
  const std::vector<BodyCharacteristics>& types = l->types;
  const std::vector<ArrayBody<T>>& bodies = l->bodies;
  const PartialWaveBasis& basis = l->basis;
  const int count = static_cast<int>(bodies.size());
  const int size = basis.Size();
  const int orders = basis.OrderCount();
  const int n_max = basis.max_order;
  // e^{i n psi_j} for n = -N..N; each body's DTM in the global frame is
  // B_global(p, n) = e^{-i p psi} B(p, n) e^{i n psi}.
  std::vector<std::vector<Complex<T>>>& turn = l->turn;
  turn.assign(count, {});
  for (int j = 0; j < count; ++j) {
    const Complex<T> unit(cos(bodies[j].orientation), sin(bodies[j].orientation));
    std::vector<Complex<T>>& e = turn[j];
    e.assign(orders, Complex<T>(T(1.0)));
    for (int n = 1; n <= n_max; ++n) {
      e[n_max + n] = e[n_max + n - 1] * unit;
      e[n_max - n] = e[n_max - n + 1] * Conj(unit);
    }
  }
  // Translations T_ji (receiving j, source i).
  std::vector<DenseMatrix<Complex<T>>>& translation = l->translation;
  translation.assign(static_cast<size_t>(count) * count, {});
  for (int j = 0; j < count; ++j) {
    for (int i = 0; i < count; ++i) {
      if (i == j) continue;
      TranslationMatrix(basis, PartialWaveKind::kOutgoing, bodies[j].x - bodies[i].x,
                        bodies[j].y - bodies[i].y, &translation[j * count + i]);
    }
  }
  // The system A_j - B_j sum_{i != j} T_ji A_i = rhs_j is solved for the scaled unknowns
  // s_j A_j with s_j(m, n) = |S_mn(k_m r_j)|, the size of each outgoing wave on the body's circle
  // (as Linton & Evans's A Z_n): the raw coefficients span ~(k a)^(2N) and the translations
  // ~(k L)^(-2N), which would leave the elimination badly scaled. Its value part is factorised
  // once (Eigen's partial-pivoting LU); the derivative parts of a scalar with derivatives follow
  // from the same factors (implicit differentiation: M dA = d(rhs) - dM A).
  Eigen::VectorXd& scale = l->scale;
  scale.resize(count * size);
  for (int j = 0; j < count; ++j) {
    const double radius = types[bodies[j].type].radius_m;
    for (int m = 0; m < basis.ModeCount(); ++m) {
      for (int n = -n_max; n <= n_max; ++n) {
        const Complex<double> v =
            RadialFunction(PartialWaveKind::kOutgoing, m, n, basis.wave_numbers[m] * radius);
        scale(j * size + basis.Index(m, n)) = std::hypot(v.re, v.im);
      }
    }
  }
  // Degrees of freedom: the force rows of bodies with radiation characteristics.
  l->dof_offset.assign(count, -1);
  int& dofs = l->dofs;
  dofs = 0;
  for (int j = 0; j < count; ++j) {
    const BodyCharacteristics& c = types[bodies[j].type];
    if (c.radiation.size() == 0) continue;
    l->dof_offset[j] = dofs;
    dofs += static_cast<int>(c.radiation.cols());
  }
}

// The value part of the (scaled) interaction system.
template <typename T>
Eigen::MatrixXcd ValueSystem(const Layout<T>& l) {
  const std::vector<BodyCharacteristics>& types = l.types;
  const std::vector<ArrayBody<T>>& bodies = l.bodies;
  const PartialWaveBasis& basis = l.basis;
  const int count = static_cast<int>(bodies.size());
  const int size = basis.Size();
  const int orders = basis.OrderCount();
  const std::vector<std::vector<Complex<T>>>& turn = l.turn;
  const std::vector<DenseMatrix<Complex<T>>>& translation = l.translation;
  std::vector<Eigen::MatrixXcd> dtm(count);  // value parts, global frame
  for (int j = 0; j < count; ++j) {
    const Eigen::MatrixXcd& b = types[bodies[j].type].diffraction_transfer;
    Eigen::VectorXcd e(size);
    for (int r = 0; r < size; ++r) e(r) = ValueOfComplex(turn[j][r % orders]);
    dtm[j] = e.conjugate().asDiagonal() * b * e.asDiagonal();
  }
  const int unknowns = count * size;
  Eigen::MatrixXcd system = Eigen::MatrixXcd::Identity(unknowns, unknowns);
  for (int j = 0; j < count; ++j) {
    for (int i = 0; i < count; ++i) {
      if (i == j) continue;
      const DenseMatrix<Complex<T>>& t = translation[j * count + i];
      // Depth modes do not mix in T_ji: multiply block by block.
      for (int m = 0; m < basis.ModeCount(); ++m) {
        Eigen::MatrixXcd block(orders, orders);
        for (int r = 0; r < orders; ++r) {
          for (int c = 0; c < orders; ++c)
            block(r, c) = ValueOfComplex(t(m * orders + r, m * orders + c));
        }
        system.block(j * size, i * size + m * orders, size, orders) -=
            dtm[j].middleCols(m * orders, orders) * block;
      }
      system.block(j * size, i * size, size, size) =
          l.scale.segment(j * size, size).asDiagonal() *
          system.block(j * size, i * size, size, size) *
          l.scale.segment(i * size, size).cwiseInverse().asDiagonal();
    }
  }
  return system;
}

// The right-hand sides (headings, then degrees of freedom) in T and the ambient incident
// coefficients of every heading at every body.
template <typename T>
void RightHandSides(const Layout<T>& l, const std::vector<double>& headings,
                    std::vector<std::vector<std::vector<Complex<T>>>>* ambient,
                    DenseMatrix<Complex<T>>* rhs) {
  using std::cos;
  using std::sin;
  using Cd = std::complex<double>;
  const std::vector<BodyCharacteristics>& types = l.types;
  const std::vector<ArrayBody<T>>& bodies = l.bodies;
  const PartialWaveBasis& basis = l.basis;
  const int count = static_cast<int>(bodies.size());
  const int size = basis.Size();
  const int orders = basis.OrderCount();
  const int n_max = basis.max_order;
  const std::vector<std::vector<Complex<T>>>& turn = l.turn;
  const double k0 = basis.wave_numbers[0];
  const int heading_count = static_cast<int>(headings.size());
  // The incident coefficients each right-hand side brings to each body: the ambient wave's
  // (i g / omega) e^{-i k (X_j cos beta + Y_j sin beta)} (-i)^n e^{-i n beta} (unit amplitude),
  // or a radiating body's own waves R_k e^{-i p psi_k} (to which B_j is not applied).
  ambient->assign(heading_count, std::vector<std::vector<Complex<T>>>(count));
  rhs->Resize(count * size, heading_count + l.dofs);
  for (int h = 0; h < heading_count; ++h) {
    const double beta = headings[h];
    for (int j = 0; j < count; ++j) {
      std::vector<Complex<T>>& a = (*ambient)[h][j];
      a.assign(size, Complex<T>());
      const T phase = -k0 * (bodies[j].x * std::cos(beta) + bodies[j].y * std::sin(beta));
      const Complex<T> common =
          Complex<T>(T(0.0), T(basis.g / basis.omega)) * Complex<T>(cos(phase), sin(phase));
      for (int n = -n_max; n <= n_max; ++n) {
        const Cd f = std::pow(Cd(0.0, -1.0), n) * std::exp(Cd(0.0, -n * beta));
        a[basis.Index(0, n)] = common * Promote<T>(f);
      }
      // B_j a in T: B_j's orientation factors carry derivatives too.
      const Eigen::MatrixXcd& b = types[bodies[j].type].diffraction_transfer;
      for (int r = 0; r < size; ++r) {
        Complex<T> sum;
        for (int c = 0; c < size; ++c) {
          if (b(r, c) == 0.0) continue;
          sum += Promote<T>(b(r, c)) * (turn[j][c % orders] * a[c]);
        }
        (*rhs)(j * size + r, h) = Conj(turn[j][r % orders]) * sum;
      }
    }
  }
  for (int j = 0; j < count; ++j) {
    if (l.dof_offset[j] < 0) continue;
    const Eigen::MatrixXcd& rad = types[bodies[j].type].radiation;
    for (int q = 0; q < rad.cols(); ++q) {
      for (int r = 0; r < size; ++r) {
        (*rhs)(j * size + r, heading_count + l.dof_offset[j] + q) =
            Conj(turn[j][r % orders]) * Promote<T>(rad(r, q));
      }
    }
  }
}

// Solves the value system for the value parts of rhs; *solution holds the unscaled outgoing
// coefficients. Returns false when the system is singular to working precision.
template <typename T>
bool SolveValues(const Layout<T>& l, const Eigen::MatrixXcd& system,
                 const DenseMatrix<Complex<T>>& rhs, Eigen::PartialPivLU<Eigen::MatrixXcd>* lu,
                 Eigen::MatrixXcd* solution) {
  const int unknowns = rhs.rows, columns = rhs.cols;
  Eigen::MatrixXcd& values = *solution;
  values.resize(unknowns, columns);
  for (int r = 0; r < unknowns; ++r) {
    for (int c = 0; c < columns; ++c) values(r, c) = l.scale(r) * ValueOfComplex(rhs(r, c));
  }
  lu->compute(system);
  values = lu->solve(values);
  if (!values.allFinite()) return false;
  // Reject a numerically singular system: the solve must reproduce its right-hand sides. A
  // partial-pivoting LU of a well-conditioned system does so to ~1e-14; a relative residual
  // above 1e-8 means a condition number beyond ~1e8, where the coefficients are not to be used.
  constexpr double kMaxRelativeResidual = 1e-8;
  {
    Eigen::MatrixXcd check(unknowns, columns);
    for (int r = 0; r < unknowns; ++r) {
      for (int c = 0; c < columns; ++c) check(r, c) = l.scale(r) * ValueOfComplex(rhs(r, c));
    }
    const double residual = (system * values - check).norm();
    if (!(residual <= kMaxRelativeResidual * std::max(check.norm(), 1e-300))) return false;
  }
  values = l.scale.cwiseInverse().asDiagonal() * values;
  return true;
}

// The outgoing coefficients in T: the values, and for a scalar with derivatives their
// derivative parts by implicit differentiation with the factors *lu.
template <typename T>
void DifferentiateSolution(const Layout<T>& l, const Eigen::PartialPivLU<Eigen::MatrixXcd>& lu,
                           const DenseMatrix<Complex<T>>& rhs, const Eigen::MatrixXcd& values,
                           DenseMatrix<Complex<T>>* out) {
  using Traits = ScalarTraits<T>;
  using Cd = std::complex<double>;
  const std::vector<BodyCharacteristics>& types = l.types;
  const std::vector<ArrayBody<T>>& bodies = l.bodies;
  const PartialWaveBasis& basis = l.basis;
  const int count = static_cast<int>(bodies.size());
  const int size = basis.Size();
  const int orders = basis.OrderCount();
  const std::vector<std::vector<Complex<T>>>& turn = l.turn;
  const std::vector<DenseMatrix<Complex<T>>>& translation = l.translation;
  // The outgoing coefficients in T. With derivatives: the residual of the system at the value
  // solution, evaluated in T, has the derivative parts d(rhs) - dM A; the translations enter it
  // through their double gradients (TranslationMatrixGradient) times the derivative parts of the
  // relative coordinates, so no product of two scalars with derivatives runs over a whole
  // matrix.
  const int unknowns = rhs.rows, columns = rhs.cols;
  DenseMatrix<Complex<T>>& outgoing = *out;
  outgoing.Resize(unknowns, columns);
  if constexpr (!Traits::kHasDerivatives) {
    for (int r = 0; r < unknowns; ++r) {
      for (int c = 0; c < columns; ++c) outgoing(r, c) = Promote<T>(values(r, c));
    }
  } else {
    constexpr int kDim = Traits::kDimension;
    std::vector<Eigen::MatrixXcd> t0(static_cast<size_t>(count) * count), t_dx(t0.size()),
        t_dy(t0.size());
    std::vector<T> shift_x(t0.size(), T(0.0)), shift_y(t0.size(), T(0.0));
    for (int j = 0; j < count; ++j) {
      for (int i = 0; i < count; ++i) {
        if (i == j) continue;
        const size_t pair = static_cast<size_t>(j) * count + i;
        const T dx = bodies[j].x - bodies[i].x, dy = bodies[j].y - bodies[i].y;
        shift_x[pair] = dx - T(ValueOf(dx));  // value 0, the derivative parts of dx
        shift_y[pair] = dy - T(ValueOf(dy));
        DenseMatrix<Complex<double>> gx, gy;
        TranslationMatrixGradient(basis, PartialWaveKind::kOutgoing, ValueOf(dx), ValueOf(dy), &gx,
                                  &gy);
        t0[pair] = ToEigen(translation[pair]);
        Eigen::MatrixXcd ex(size, size), ey(size, size);
        for (int r = 0; r < size; ++r) {
          for (int c = 0; c < size; ++c) {
            ex(r, c) = Cd(gx(r, c).re, gx(r, c).im);
            ey(r, c) = Cd(gy(r, c).re, gy(r, c).im);
          }
        }
        t_dx[pair] = std::move(ex);
        t_dy[pair] = std::move(ey);
      }
    }
    std::vector<Eigen::MatrixXcd> derivative(kDim, Eigen::MatrixXcd(unknowns, columns));
    std::vector<Complex<T>> incident(size);
    for (int c = 0; c < columns; ++c) {
      for (int j = 0; j < count; ++j) {
        Eigen::VectorXcd w = Eigen::VectorXcd::Zero(size);
        for (int r = 0; r < size; ++r) incident[r] = Complex<T>();
        for (int i = 0; i < count; ++i) {
          if (i == j) continue;
          const size_t pair = static_cast<size_t>(j) * count + i;
          const auto a = values.col(c).segment(i * size, size);
          w += t0[pair] * a;
          const Eigen::VectorXcd wx = t_dx[pair] * a, wy = t_dy[pair] * a;
          for (int r = 0; r < size; ++r) {
            incident[r] += Complex<T>(wx(r).real() * shift_x[pair] + wy(r).real() * shift_y[pair],
                                      wx(r).imag() * shift_x[pair] + wy(r).imag() * shift_y[pair]);
          }
        }
        for (int r = 0; r < size; ++r) incident[r] += Promote<T>(w(r));
        const Eigen::MatrixXcd& b = types[bodies[j].type].diffraction_transfer;
        for (int r = 0; r < size; ++r) {
          Complex<T> sum;
          for (int k = 0; k < size; ++k) {
            if (b(r, k) == 0.0) continue;
            sum += Promote<T>(b(r, k)) * (turn[j][k % orders] * incident[k]);
          }
          const Complex<T> residual = rhs(j * size + r, c) + Conj(turn[j][r % orders]) * sum;
          for (int d = 0; d < kDim; ++d) {
            derivative[d](j * size + r, c) =
                l.scale(j * size + r) *
                Cd(Traits::Derivative(residual.re, d), Traits::Derivative(residual.im, d));
          }
        }
      }
    }
    Eigen::MatrixXcd stacked(unknowns, columns * kDim);
    for (int d = 0; d < kDim; ++d) stacked.middleCols(d * columns, columns) = derivative[d];
    stacked = l.scale.cwiseInverse().asDiagonal() * lu.solve(stacked);
    std::vector<double> re(kDim), im(kDim);
    for (int r = 0; r < unknowns; ++r) {
      for (int c = 0; c < columns; ++c) {
        for (int d = 0; d < kDim; ++d) {
          re[d] = stacked(r, d * columns + c).real();
          im[d] = stacked(r, d * columns + c).imag();
        }
        outgoing(r, c) = Complex<T>(Traits::FromParts(values(r, c).real(), re.data()),
                                    Traits::FromParts(values(r, c).imag(), im.data()));
      }
    }
  }
}

// Excitation, scattered coefficients and radiation forces from the outgoing coefficients.
template <typename T>
void CollectForces(const Layout<T>& l,
                   const std::vector<std::vector<std::vector<Complex<T>>>>& ambient,
                   const DenseMatrix<Complex<T>>& outgoing, ArraySolution<T>* solution) {
  const std::vector<BodyCharacteristics>& types = l.types;
  const std::vector<ArrayBody<T>>& bodies = l.bodies;
  const PartialWaveBasis& basis = l.basis;
  const int count = static_cast<int>(bodies.size());
  const int size = basis.Size();
  const int orders = basis.OrderCount();
  const std::vector<std::vector<Complex<T>>>& turn = l.turn;
  const std::vector<DenseMatrix<Complex<T>>>& translation = l.translation;
  const int heading_count = static_cast<int>(ambient.size());
  // Forces: body j's force transfer in its own frame times the incident coefficients, its
  // ambient ones plus the others' outgoing waves translated, G_ji = F_j e^{i n psi_j} T_ji
  // formed once per pair.
  std::vector<DenseMatrix<Complex<T>>> gain(static_cast<size_t>(count) * count);
  std::vector<DenseMatrix<Complex<T>>> own(count);  // F_j e^{i n psi_j}
  for (int j = 0; j < count; ++j) {
    const Eigen::MatrixXcd& f = types[bodies[j].type].force_transfer;
    const int rows = static_cast<int>(f.rows());
    own[j].Resize(rows, size);
    for (int p = 0; p < rows; ++p) {
      for (int k = 0; k < size; ++k) {
        if (f(p, k) != 0.0) own[j](p, k) = Promote<T>(f(p, k)) * turn[j][k % orders];
      }
    }
    for (int i = 0; i < count; ++i) {
      if (i == j) continue;
      const DenseMatrix<Complex<T>>& t = translation[static_cast<size_t>(j) * count + i];
      DenseMatrix<Complex<T>>& g = gain[static_cast<size_t>(j) * count + i];
      g.Resize(rows, size);
      for (int p = 0; p < rows; ++p) {
        for (int k = 0; k < size; ++k) {
          if (f(p, k) == 0.0) continue;
          for (int c = 0; c < size; ++c) g(p, c) += own[j](p, k) * t(k, c);
        }
      }
    }
  }
  auto forces_from_others = [&](int j, int col, const std::vector<Complex<T>>* extra) {
    const int rows = own[j].rows;
    std::vector<Complex<T>> force(rows, Complex<T>());
    for (int p = 0; p < rows; ++p) {
      if (extra != nullptr) {
        for (int k = 0; k < size; ++k) force[p] += own[j](p, k) * (*extra)[k];
      }
      for (int i = 0; i < count; ++i) {
        if (i == j) continue;
        const DenseMatrix<Complex<T>>& g = gain[static_cast<size_t>(j) * count + i];
        for (int c = 0; c < size; ++c) force[p] += g(p, c) * outgoing(i * size + c, col);
      }
    }
    return force;
  };
  solution->excitation.assign(count, DenseMatrix<Complex<T>>());
  solution->scattered.assign(count, DenseMatrix<Complex<T>>());
  for (int j = 0; j < count; ++j) {
    const int rows = static_cast<int>(types[bodies[j].type].force_transfer.rows());
    solution->excitation[j].Resize(rows, heading_count);
    solution->scattered[j].Resize(size, heading_count);
    for (int h = 0; h < heading_count; ++h) {
      const std::vector<Complex<T>> force = forces_from_others(j, h, &ambient[h][j]);
      for (int p = 0; p < rows; ++p) solution->excitation[j](p, h) = force[p];
      for (int r = 0; r < size; ++r) solution->scattered[j](r, h) = outgoing(j * size + r, h);
    }
  }
  solution->radiation_force.Resize(l.dofs, l.dofs);
  for (int k = 0; k < count; ++k) {
    if (l.dof_offset[k] < 0) continue;
    const BodyCharacteristics& ck = types[bodies[k].type];
    for (int q = 0; q < ck.radiation.cols(); ++q) {
      const int col = l.dof_offset[k] + q;
      for (int j = 0; j < count; ++j) {
        if (l.dof_offset[j] < 0) continue;
        const std::vector<Complex<T>> force = forces_from_others(j, heading_count + col, nullptr);
        for (int p = 0; p < static_cast<int>(force.size()); ++p) {
          solution->radiation_force(l.dof_offset[j] + p, col) = force[p];
        }
      }
      for (int p = 0; p < ck.radiation.cols(); ++p) {
        solution->radiation_force(l.dof_offset[k] + p, col) +=
            Complex<T>(T(-ck.damping(p, q)), T(-basis.omega * ck.added_mass(p, q)));
      }
    }
  }
}

}  // namespace interaction_internal

// Solves the layout `bodies` (types index `types`) for the plane-wave headings [rad] and, for
// the bodies with radiation characteristics, every mode. Throws InputError (CheckArrayLayout)
// for a bad layout. Returns false (solution unspecified) when the interaction system is
// singular or not finite.
template <typename T>
bool SolveArray(const std::vector<BodyCharacteristics>& types,
                const std::vector<ArrayBody<T>>& bodies, const std::vector<double>& headings,
                ArraySolution<T>* solution) {
  FLAPFARM_CHECK(solution != nullptr);
  {
    std::vector<int> body_types;
    std::vector<double> x, y;
    for (const ArrayBody<T>& b : bodies) {
      body_types.push_back(b.type);
      x.push_back(ValueOf(b.x));
      y.push_back(ValueOf(b.y));
    }
    CheckArrayLayout(types, body_types, x, y);
  }
  interaction_internal::Layout<T> layout{types, bodies, types.front().basis, {}, {}, {}, {}, 0};
  interaction_internal::PrepareLayout(&layout);
  std::vector<std::vector<std::vector<Complex<T>>>> ambient;
  DenseMatrix<Complex<T>> rhs;
  interaction_internal::RightHandSides(layout, headings, &ambient, &rhs);
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu;
  Eigen::MatrixXcd values;
  if (!interaction_internal::SolveValues(layout, interaction_internal::ValueSystem(layout), rhs,
                                         &lu, &values)) {
    return false;
  }
  DenseMatrix<Complex<T>> outgoing;
  interaction_internal::DifferentiateSolution(layout, lu, rhs, values, &outgoing);
  solution->dof_offset = layout.dof_offset;
  interaction_internal::CollectForces(layout, ambient, outgoing, solution);
  return true;
}

}  // namespace flapfarm::hydro

#endif  // FLAPFARM_HYDRO_INTERACTION_INTERACTION_SOLVER_H_
