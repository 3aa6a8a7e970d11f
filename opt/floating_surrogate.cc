#include "opt/floating_surrogate.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <sstream>

#include "base/check.h"
#include "base/error.h"
#include "hydro/mesh/floating_platform.h"
#include "hydro/waves/dispersion.h"
#include "opt/spline.h"

namespace flapfarm::opt {

using Complex = std::complex<double>;

struct FloatingSystemSurrogate::Table {
  // Entry e of the database at this frequency is exp(i phase(e) d) y_e(d); y's samples by column
  // in the order of separations_.
  Eigen::MatrixXcd y;
  Eigen::VectorXd phase;  // [rad/m]
  std::shared_ptr<const NaturalSplineBasis> basis;
};

namespace {

constexpr const char* kKey = "floating_surrogate";

// An entry below this fraction of its block's largest is zero by symmetry or rounding (sway,
// roll and yaw excitation in head seas: ~1e-16 of the surge's) and is measured against that floor.
constexpr double kNegligible = 1e-6;

[[noreturn]] void Fail(const std::string& message) { throw InputError("", 0, kKey, message); }

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Calls f(z, phase) on every entry the surrogate models at frequency w, in one fixed order; z is
// a complex view of the entry (A + i B for a pair of real matrices; written back after f, so f
// may read or write it), phase [rad/m] the incident or far-field phase rate taken out of it.
// hinge_rate[b] = dx/dd of body b's hinge (0 for the platform, body 0).
template <typename F>
void VisitEntries(const std::vector<double>& hinge_rate, int w, hydro::FloatingSystemDatabase* db,
                  F&& f) {
  const double omega = db->hydro.omegas[w];
  const hydro::Environment& env = db->hydro.environment;
  const double k = hydro::WaveNumber(omega, env.depth_m, env.g_m_s2);
  const std::vector<double>& headings = db->hydro.headings;
  auto pair = [&](Eigen::MatrixXd* a, Eigen::MatrixXd* b) {
    for (Eigen::Index j = 0; j < a->cols(); ++j) {
      for (Eigen::Index i = 0; i < a->rows(); ++i) {
        Complex z((*a)(i, j), (*b)(i, j));
        f(z, 0.0);
        (*a)(i, j) = z.real();
        (*b)(i, j) = z.imag();
      }
    }
  };
  // Excitation of rows whose body is mode_bodies[row]: X = exp(-i k x cos beta) Y.
  auto excitation = [&](const std::vector<int>& mode_bodies, Eigen::MatrixXcd* x) {
    for (Eigen::Index h = 0; h < x->cols(); ++h) {
      for (Eigen::Index i = 0; i < x->rows(); ++i) {
        f((*x)(i, h), -k * hinge_rate[mode_bodies[i]] * std::cos(headings[h]));
      }
    }
  };
  for (hydro::HydroDatabase* d : {&db->hydro, &db->bodies}) {
    pair(&d->added_mass[w], &d->damping[w]);
    excitation(d->mode_bodies, &d->excitation[w]);
  }
  // Kochin functions: a source at x carries exp(+i k x cos theta) in the far field.
  hydro::KochinFunctions& g = db->kochin[w];
  const std::vector<int>& bodies = db->hydro.mode_bodies;
  for (Eigen::Index j = 0; j < g.radiation.cols(); ++j) {
    for (Eigen::Index a = 0; a < g.radiation.rows(); ++a) {
      f(g.radiation(a, j), k * hinge_rate[bodies[j]] * std::cos(g.angles[a]));
    }
  }
  for (Eigen::Index j = 0; j < g.radiation_forward.cols(); ++j) {
    for (Eigen::Index h = 0; h < g.radiation_forward.rows(); ++h) {
      f(g.radiation_forward(h, j), k * hinge_rate[bodies[j]] * std::cos(g.headings[h]));
    }
  }
  for (Eigen::Index j = 0; j < g.diffraction.size(); ++j) f(g.diffraction.data()[j], 0.0);
  for (Eigen::Index j = 0; j < g.diffraction_forward.size(); ++j) {
    f(g.diffraction_forward.data()[j], 0.0);
  }
}

void CheckSameLayout(const hydro::FloatingSystemDatabase& a, const hydro::FloatingSystemDatabase& b,
                     const std::string& where) {
  if (a.hydro.omegas != b.hydro.omegas) Fail(where + ": omegas differ from the first sample's");
  if (a.hydro.headings != b.hydro.headings) {
    Fail(where + ": headings differ from the first sample's");
  }
  if (a.hydro.mode_names != b.hydro.mode_names || a.hydro.mode_bodies != b.hydro.mode_bodies ||
      a.bodies.mode_names != b.bodies.mode_names || a.bodies.mode_bodies != b.bodies.mode_bodies) {
    Fail(where + ": modes or bodies differ from the first sample's");
  }
  if (a.kochin.size() != b.kochin.size()) Fail(where + ": Kochin functions per frequency differ");
  for (size_t w = 0; w < a.kochin.size(); ++w) {
    if (a.kochin[w].angles != b.kochin[w].angles) Fail(where + ": Kochin angles differ");
  }
}

void CheckComplete(const hydro::FloatingSystemDatabase& db, const std::string& where) {
  const int nw = static_cast<int>(db.hydro.omegas.size());
  const int m = db.hydro.ModeCount(), mb = db.bodies.ModeCount();
  const int nh = static_cast<int>(db.hydro.headings.size());
  if (nw < 1 || m < 7 || static_cast<int>(db.kochin.size()) != nw) {
    Fail(where + ": expected >= 1 frequency, >= 7 modes and one Kochin set per frequency");
  }
  for (int w = 0; w < nw; ++w) {
    const std::string at = where + ", omega " + Num(db.hydro.omegas[w]) + ": ";
    const hydro::KochinFunctions& g = db.kochin[w];
    const bool sizes = static_cast<int>(db.hydro.added_mass.size()) == nw &&
                       db.hydro.added_mass[w].rows() == m && db.hydro.damping[w].rows() == m &&
                       db.hydro.excitation[w].rows() == m && db.hydro.excitation[w].cols() == nh &&
                       static_cast<int>(db.bodies.added_mass.size()) == nw &&
                       db.bodies.added_mass[w].rows() == mb && db.bodies.damping[w].rows() == mb &&
                       db.bodies.excitation[w].rows() == mb && g.radiation.cols() == m &&
                       g.radiation.rows() == static_cast<Eigen::Index>(g.angles.size()) &&
                       g.radiation_forward.rows() == nh && g.diffraction_forward.size() == nh;
    if (!sizes) Fail(at + "coefficient or Kochin sizes do not match the modes (failed frequency?)");
    const bool finite = db.hydro.added_mass[w].allFinite() && db.hydro.damping[w].allFinite() &&
                        db.hydro.excitation[w].allFinite() && db.bodies.added_mass[w].allFinite() &&
                        db.bodies.damping[w].allFinite() && db.bodies.excitation[w].allFinite() &&
                        g.radiation.allFinite() && g.diffraction.allFinite();
    if (!finite) Fail(at + "non-finite coefficients (failed BEM frequency?)");
  }
}

std::vector<double> HingeRates(int flap_count) {
  // x_i(d) of FloatingPlatformGeometry::HingeX is linear in d: its value at d = 1 m is the rate.
  hydro::FloatingPlatformGeometry g;
  g.flap_count = flap_count;
  g.separation_m = 1.0;
  std::vector<double> rate(1, 0.0);  // body 0: the platform
  for (int i = 0; i < flap_count; ++i) rate.push_back(g.HingeX(i));
  return rate;
}

}  // namespace

FloatingSystemSurrogate FloatingSystemSurrogate::Build(
    const std::vector<FloatingSystemSample>& samples) {
  if (samples.size() < 3) {
    Fail("needs the BEM at >= 3 separations, got " + std::to_string(samples.size()));
  }
  std::vector<const FloatingSystemSample*> sorted;
  for (const FloatingSystemSample& s : samples) {
    const std::string where = "separation " + Num(s.separation_m) + " m";
    if (!(s.separation_m > 0.0) || !std::isfinite(s.separation_m)) {
      Fail(where + ": separation must be > 0");
    }
    CheckComplete(s.database, where);
    CheckSameLayout(samples.front().database, s.database, where);
    sorted.push_back(&s);
  }
  std::sort(sorted.begin(), sorted.end(),
            [](const FloatingSystemSample* a, const FloatingSystemSample* b) {
              return a->separation_m < b->separation_m;
            });
  FloatingSystemSurrogate s;
  for (const FloatingSystemSample* x : sorted) s.separations_.push_back(x->separation_m);
  for (size_t i = 1; i < s.separations_.size(); ++i) {
    if (s.separations_[i] - s.separations_[i - 1] < 1e-9 * s.separations_.back()) {
      Fail("separation " + Num(s.separations_[i]) + " m twice");
    }
  }
  s.layout_ = sorted.front()->database;
  s.flap_count_ = s.layout_.hydro.ModeCount() - 6;
  const std::vector<double> rate = HingeRates(s.flap_count_);
  const auto basis = std::make_shared<const NaturalSplineBasis>(s.separations_);
  const int ns = static_cast<int>(sorted.size());
  for (size_t w = 0; w < s.layout_.hydro.omegas.size(); ++w) {
    Table t;
    t.basis = basis;
    std::vector<double> phase;
    std::vector<std::vector<Complex>> columns(ns);
    for (int c = 0; c < ns; ++c) {
      hydro::FloatingSystemDatabase db = sorted[c]->database;
      const double d = sorted[c]->separation_m;
      phase.clear();
      VisitEntries(rate, static_cast<int>(w), &db, [&](Complex& z, double p) {
        columns[c].push_back(z * std::exp(Complex(0.0, -p * d)));
        phase.push_back(p);
      });
    }
    t.y.resize(static_cast<Eigen::Index>(columns[0].size()), ns);
    for (int c = 0; c < ns; ++c) {
      t.y.col(c) = Eigen::Map<const Eigen::VectorXcd>(columns[c].data(), t.y.rows());
    }
    t.phase = Eigen::Map<const Eigen::VectorXd>(phase.data(), t.y.rows());
    s.tables_.push_back(std::make_shared<const Table>(std::move(t)));
  }
  // The layout keeps sizes and names; the fields At does not model are cleared.
  for (hydro::HydroDatabase* d : {&s.layout_.hydro, &s.layout_.bodies}) {
    d->froude_krylov.clear();
    d->diffraction.clear();
    d->haskind.clear();
    d->summaries.clear();
    d->restoring.setZero();
  }
  return s;
}

void FloatingSystemSurrogate::At(double separation_m, hydro::FloatingSystemDatabase* database,
                                 hydro::FloatingSystemDatabase* d_database) const {
  FLAPFARM_CHECK(database != nullptr);
  const double lo = separations_.front(), hi = separations_.back();
  if (!(separation_m >= lo - 1e-12 * hi && separation_m <= hi * (1.0 + 1e-12))) {
    throw InputError("", 0, "separation_m",
                     "separation " + Num(separation_m) + " m outside the floating surrogate's [" +
                         Num(lo) + ", " + Num(hi) + "] m (it never extrapolates)");
  }
  const double d = std::clamp(separation_m, lo, hi);
  *database = layout_;
  if (d_database != nullptr) *d_database = layout_;
  const std::vector<double> rate = HingeRates(flap_count_);
  std::vector<double> sw, sdw;
  tables_.front()->basis->Weights(d, &sw, &sdw);
  const Eigen::Map<const Eigen::VectorXd> wv(sw.data(), sw.size()), dwv(sdw.data(), sdw.size());
  for (size_t w = 0; w < tables_.size(); ++w) {
    const Table& t = *tables_[w];
    const Eigen::VectorXcd y = t.y * wv.cast<Complex>();
    const Eigen::VectorXcd dy = t.y * dwv.cast<Complex>();
    Eigen::Index e = 0;
    VisitEntries(rate, static_cast<int>(w), database, [&](Complex& z, double) {
      z = std::exp(Complex(0.0, t.phase(e) * d)) * y(e);
      ++e;
    });
    if (d_database == nullptr) continue;
    e = 0;
    VisitEntries(rate, static_cast<int>(w), d_database, [&](Complex& z, double) {
      const Complex p(0.0, t.phase(e));
      z = std::exp(p * d) * (dy(e) + p * y(e));
      ++e;
    });
  }
}

std::string FloatingSurrogateError::BriefReport() const {
  std::ostringstream s;
  s.precision(3);
  s << "d = " << separation_m << " m";
  if (std::isfinite(max_omega_rad_s)) s << " (omega <= " << max_omega_rad_s << " rad/s)";
  s << ": radiation " << 100 * radiation_relative << " %, X " << 100 * excitation_relative
    << " %, flap forces " << 100 * body_force_relative << " %, Kochin " << 100 * kochin_relative
    << " %";
  return s.str();
}

FloatingSurrogateError MeasureFloatingSurrogateError(const FloatingSystemSurrogate& surrogate,
                                                     const FloatingSystemSample& held_out,
                                                     double max_omega_rad_s) {
  CheckComplete(held_out.database, "held-out separation " + Num(held_out.separation_m) + " m");
  hydro::FloatingSystemDatabase s;
  surrogate.At(held_out.separation_m, &s);
  CheckSameLayout(s, held_out.database, "held-out separation " + Num(held_out.separation_m) + " m");
  FloatingSurrogateError e;
  e.separation_m = held_out.separation_m;
  e.max_omega_rad_s = max_omega_rad_s;
  const hydro::FloatingSystemDatabase& b = held_out.database;
  // The radiation q = A - i B / omega (the impedance over i omega, as opt/surrogate.h fits it),
  // entry (i, j) against sqrt(|q_ii q_jj|) floored at kNegligible of the largest |q_ii|.
  auto radiation = [](const Eigen::MatrixXcd& x, const Eigen::MatrixXcd& ref) {
    const double floor = kNegligible * ref.diagonal().cwiseAbs().maxCoeff();
    double worst = 0.0;
    for (Eigen::Index i = 0; i < ref.rows(); ++i) {
      for (Eigen::Index j = 0; j < ref.cols(); ++j) {
        const double scale = std::max(std::sqrt(std::abs(ref(i, i)) * std::abs(ref(j, j))), floor);
        if (scale > 0.0) worst = std::max(worst, std::abs(x(i, j) - ref(i, j)) / scale);
      }
    }
    return worst;
  };
  // Each row of a block against its own largest entry, floored at kNegligible of the block's.
  auto by_row = [](const Eigen::MatrixXcd& x, const Eigen::MatrixXcd& ref) {
    const double floor = kNegligible * ref.cwiseAbs().maxCoeff();
    double worst = 0.0;
    for (Eigen::Index i = 0; i < ref.rows(); ++i) {
      const double scale = std::max(ref.row(i).cwiseAbs().maxCoeff(), floor);
      if (scale > 0.0) {
        worst = std::max(worst, (x.row(i) - ref.row(i)).cwiseAbs().maxCoeff() / scale);
      }
    }
    return worst;
  };
  // The flaps' surge and heave rows of `bodies` (the hinge forces).
  std::vector<Eigen::Index> rows;
  for (int r = 6; r < b.bodies.ModeCount(); ++r) {
    if (r % 6 == 0 || r % 6 == 2) rows.push_back(r);
  }
  auto flap_rows = [&](const Eigen::MatrixXcd& x) {
    Eigen::MatrixXcd out(static_cast<Eigen::Index>(rows.size()), x.cols());
    for (size_t k = 0; k < rows.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = x.row(rows[k]);
    return out;
  };
  using CMatrix = Eigen::MatrixXcd;
  for (size_t w = 0; w < b.hydro.omegas.size(); ++w) {
    if (b.hydro.omegas[w] > max_omega_rad_s) continue;
    const double omega = b.hydro.omegas[w];
    auto q = [omega](const Eigen::MatrixXd& am, const Eigen::MatrixXd& bm) {
      return CMatrix(am.cast<std::complex<double>>() -
                     std::complex<double>(0.0, 1.0 / omega) * bm.cast<std::complex<double>>());
    };
    e.radiation_relative =
        std::max(e.radiation_relative, radiation(q(s.hydro.added_mass[w], s.hydro.damping[w]),
                                                 q(b.hydro.added_mass[w], b.hydro.damping[w])));
    e.excitation_relative =
        std::max(e.excitation_relative, by_row(s.hydro.excitation[w], b.hydro.excitation[w]));
    e.body_force_relative =
        std::max({e.body_force_relative,
                  by_row(flap_rows(q(s.bodies.added_mass[w], s.bodies.damping[w])),
                         flap_rows(q(b.bodies.added_mass[w], b.bodies.damping[w]))),
                  by_row(flap_rows(s.bodies.excitation[w]), flap_rows(b.bodies.excitation[w]))});
    const hydro::KochinFunctions &gs = s.kochin[w], &gb = b.kochin[w];
    e.kochin_relative = std::max(
        {e.kochin_relative,
         by_row(CMatrix(gs.radiation.transpose()), CMatrix(gb.radiation.transpose())),
         by_row(CMatrix(gs.diffraction.transpose()), CMatrix(gb.diffraction.transpose()))});
  }
  return e;
}

}  // namespace flapfarm::opt
