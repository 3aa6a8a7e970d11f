#include "studies/array_layout_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/block_runner.h"
#include "base/byte_stream.h"
#include "base/check.h"
#include "hydro/bem/modes.h"
#include "hydro/dynamics/power_matrix.h"
#include "hydro/dynamics/system_model.h"
#include "hydro/interaction/array_coefficients.h"
#include "hydro/interaction/bem_characteristics.h"
#include "hydro/mesh/array_layout.h"
#include "hydro/waves/climate.h"
#include "hydro/waves/climate_io.h"
#include "hydro/waves/spectrum.h"
#include "opt/ipopt_driver.h"
#include "opt/layout_problem.h"
#include "opt/nlopt_driver.h"
#include "studies/device_model.h"
#include "studies/svg_plot.h"

namespace flapfarm::studies {
namespace {

// A flap's characteristics at one frequency as bytes, bit for bit (a block of the job's runner),
// and back; the partial-wave basis is rebuilt from the frequency, as every process would.
void PutMatrix(const Eigen::MatrixXcd& m, ByteWriter* w) {
  w->Put(static_cast<int64_t>(m.rows()));
  w->Put(static_cast<int64_t>(m.cols()));
  std::vector<double> v;
  for (Eigen::Index k = 0; k < m.size(); ++k) {
    v.push_back(m.data()[k].real());
    v.push_back(m.data()[k].imag());
  }
  w->PutDoubles(v);
}

bool GetMatrix(ByteReader* in, Eigen::MatrixXcd* m) {
  int64_t rows = 0, cols = 0;
  std::vector<double> v;
  if (!in->Get(&rows) || !in->Get(&cols) || !in->GetDoubles(&v) || rows < 0 || cols < 0 ||
      static_cast<int64_t>(v.size()) != 2 * rows * cols) {
    return false;
  }
  m->resize(rows, cols);
  for (Eigen::Index k = 0; k < m->size(); ++k) m->data()[k] = {v[2 * k], v[2 * k + 1]};
  return true;
}

std::string EncodeCharacteristics(const hydro::BodyCharacteristics& c) {
  ByteWriter w;
  w.Put(c.radius_m);
  w.Put(static_cast<uint32_t>(c.force_names.size()));
  for (const std::string& n : c.force_names) w.PutString(n);
  PutMatrix(c.diffraction_transfer, &w);
  PutMatrix(c.force_transfer, &w);
  PutMatrix(c.radiation, &w);
  PutMatrix(c.added_mass.cast<std::complex<double>>(), &w);
  PutMatrix(c.damping.cast<std::complex<double>>(), &w);
  return w.Take();
}

hydro::BodyCharacteristics DecodeCharacteristics(const std::string& bytes,
                                                 hydro::PartialWaveBasis basis) {
  ByteReader in(bytes);
  hydro::BodyCharacteristics c;
  c.basis = std::move(basis);
  uint32_t names = 0;
  bool ok = in.Get(&c.radius_m) && in.Get(&names);
  for (uint32_t k = 0; ok && k < names; ++k) {
    c.force_names.emplace_back();
    ok = in.GetString(&c.force_names.back());
  }
  Eigen::MatrixXcd a, b;
  ok = ok && GetMatrix(&in, &c.diffraction_transfer) && GetMatrix(&in, &c.force_transfer) &&
       GetMatrix(&in, &c.radiation) && GetMatrix(&in, &a) && GetMatrix(&in, &b) && in.AtEnd();
  FLAPFARM_CHECK_MSG(ok, "a block of flap characteristics does not decode");
  c.added_mass = a.real();
  c.damping = b.real();
  return c;
}

constexpr double kDegToRad = M_PI / 180.0;
// The partial-wave expansions hold outside the circumscribing circle; the characteristics are
// computed on a circle this much larger than the mesh's, so the vertices on it are inside
// (BodyCharacteristicsFromBem refuses a vertex outside), as in the interaction validation tests.
constexpr double kRadiusMargin = 1.0001;

// The [aep] irregular grid: irregular_frequencies omegas equally spaced between the periods.
std::vector<double> GridOmegas(const AepConfig& ac) {
  const double w0 = 2 * M_PI / ac.irregular_period_max_s, w1 = 2 * M_PI / ac.irregular_period_min_s;
  std::vector<double> omegas;
  for (int k = 0; k < ac.irregular_frequencies; ++k) {
    omegas.push_back(w0 + (w1 - w0) * k / (ac.irregular_frequencies - 1));
  }
  return omegas;
}

// The hinge coefficients of `bodies` at every omega of the grid, from the interaction model.
std::vector<hydro::SystemCoefficients<double>> ArrayGrid(
    const std::vector<hydro::BodyCharacteristics>& flap_at_omega,
    const std::vector<hydro::ArrayBody<double>>& bodies, double heading_rad) {
  std::vector<hydro::SystemCoefficients<double>> grid(flap_at_omega.size());
  for (size_t w = 0; w < flap_at_omega.size(); ++w) {
    if (!hydro::ArraySystemCoefficients({flap_at_omega[w]}, bodies, heading_rad, &grid[w])) {
      throw std::runtime_error("the interaction system of the layout is singular at omega = " +
                               FormatNumber(flap_at_omega[w].basis.omega) + " rad/s");
    }
  }
  return grid;
}

struct ClimateEnergy {
  std::vector<double> flap_wh;  // [Wh] per flap
  int bins = 0;
  int max_iteration_bins = 0;  // drag fixed point not within tolerance (power still counted)
};

// AEP per flap [Wh] over every (Hs, Te) bin of `table` (direction marginal) with occurrence > 0:
// the system model's irregular power (SolveIrregularPower) times 8766 h and the occurrence.
ClimateEnergy AnnualEnergyOverClimate(const std::vector<hydro::SystemCoefficients<double>>& grid,
                                      const std::vector<double>& omegas,
                                      const hydro::SystemMechanics<double>& m,
                                      const hydro::OccurrenceTable& table,
                                      const StudyConfig& config, const std::string& what) {
  ClimateEnergy e;
  e.flap_wh.assign(m.flap_count, 0.0);
  std::vector<double> power;
  std::vector<hydro::SystemSolution<double>> work;
  for (int i = 0; i < table.HsCount(); ++i) {
    for (int j = 0; j < table.TeCount(); ++j) {
      const double f = table.At(0, i, j);
      if (!(f > 0.0)) continue;
      const double hs = table.hs.centres[i], te = table.te.centres[j];
      const std::vector<double> density =
          hydro::WaveSpectrum::FromEnergyPeriod(config.spectrum, hs, te).Density(omegas);
      const hydro::DynamicsSummary s =
          hydro::SolveIrregularPower(grid, density, m, config.dynamics, &power, &work);
      if (s.termination == hydro::DynamicsTermination::kNumericalFailure) {
        throw std::runtime_error("irregular response of the " + what +
                                 " at Hs = " + FormatNumber(hs) + " m, Te = " + FormatNumber(te) +
                                 " s failed: " + s.message);
      }
      if (s.termination == hydro::DynamicsTermination::kMaxIterations) ++e.max_iteration_bins;
      ++e.bins;
      for (int k = 0; k < m.flap_count; ++k) e.flap_wh[k] += hydro::kHoursPerYear * f * power[k];
    }
  }
  return e;
}

// Plan view of the array: lease polygon, each flap's footprint coloured by its q-factor, its
// index, and the wave direction.
std::string LayoutSvg(const hydro::ArrayLayout& layout, const hydro::LayoutOptions& o,
                      const std::vector<double>& q, double wave_heading_rad) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  auto grow = [&](double x, double y) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  };
  for (const hydro::LayoutFlap& f : layout.flaps) {
    grow(f.x_m - layout.flap_radius_m, f.y_m - layout.flap_radius_m);
    grow(f.x_m + layout.flap_radius_m, f.y_m + layout.flap_radius_m);
  }
  for (size_t k = 0; k < o.lease_x_m.size(); ++k) grow(o.lease_x_m[k], o.lease_y_m[k]);
  const double pad = 0.08 * std::max(x1 - x0, y1 - y0) + 10.0;
  x0 -= pad;
  x1 += pad;
  y0 -= pad;
  y1 += pad;
  // The plan at one scale in x and y, fitted into at most kMaxWidthPx x kMaxHeightPx; the text
  // below needs kMinWidthPx.
  constexpr double kMaxWidthPx = 640.0, kMaxHeightPx = 560.0, kMinWidthPx = 520.0;
  const double scale = std::min(kMaxWidthPx / (x1 - x0), kMaxHeightPx / (y1 - y0));
  const double plan_width_px = (x1 - x0) * scale;
  const double width_px = std::max(kMinWidthPx, plan_width_px);
  const double height_px = (y1 - y0) * scale;
  // y up in the plan: SVG y runs down.
  auto px = [&](double x) { return (x - x0) * scale; };  // the plan at the left
  auto py = [&](double y) { return height_px - (y - y0) * scale; };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_px << "\" height=\""
    << height_px + 40 << "\" viewBox=\"0 0 " << width_px << " " << height_px + 40
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s << "<rect x=\"0\" y=\"0\" width=\"" << width_px << "\" height=\"" << height_px
    << "\" fill=\"#eef5fb\"/>\n";
  if (!o.lease_x_m.empty()) {
    s << "<polygon fill=\"none\" stroke=\"#555\" stroke-dasharray=\"6 4\" points=\"";
    for (size_t k = 0; k < o.lease_x_m.size(); ++k) {
      s << px(o.lease_x_m[k]) << "," << py(o.lease_y_m[k]) << " ";
    }
    s << "\"><title>lease area</title></polygon>\n";
  }
  double qmin = 1e300, qmax = -1e300;
  for (double v : q) {
    qmin = std::min(qmin, v);
    qmax = std::max(qmax, v);
  }
  const double span = qmax - qmin > 1e-12 ? qmax - qmin : 1.0;
  for (size_t k = 0; k < layout.flaps.size(); ++k) {
    const hydro::LayoutFlap& f = layout.flaps[k];
    // Colour from blue (lowest q) to red (highest).
    const double t = (q[k] - qmin) / span;
    const int red = static_cast<int>(40 + 200 * t), blue = static_cast<int>(240 - 200 * t);
    const double w = o.flap_width_m * scale, h = std::max(2.0, o.flap_thickness_m * scale);
    s << "<g transform=\"translate(" << px(f.x_m) << "," << py(f.y_m) << ") rotate("
      << -f.heading_rad / kDegToRad << ")\"><rect x=\"" << -h / 2 << "\" y=\"" << -w / 2
      << "\" width=\"" << h << "\" height=\"" << w << "\" fill=\"rgb(" << red << ",60," << blue
      << ")\"><title>flap " << k << " (unit " << f.unit << "): q = " << FormatNumber(q[k], 4)
      << "</title></rect></g>\n";
    s << "<text x=\"" << px(f.x_m) + 6 << "\" y=\"" << py(f.y_m) - 0.5 * w - 3 << "\">" << k
      << "</text>\n";
  }
  // Wave direction arrow in the top-left corner.
  const double ax = width_px - 45, ay = 30, len = 28;  // top right, over the plan's padding
  const double bx = ax + len * std::cos(wave_heading_rad),
               by = ay - len * std::sin(wave_heading_rad);
  s << "<line x1=\"" << ax << "\" y1=\"" << ay << "\" x2=\"" << bx << "\" y2=\"" << by
    << "\" stroke=\"#036\" stroke-width=\"2\"/><circle cx=\"" << bx << "\" cy=\"" << by
    << "\" r=\"3\" fill=\"#036\"/><text x=\"" << ax - 5 << "\" y=\"" << ay + 22
    << "\">waves</text>\n";
  s << "<text x=\"8\" y=\"" << height_px + 16 << "\">x from " << FormatNumber(x0, 4) << " to "
    << FormatNumber(x1, 4) << " m, y from " << FormatNumber(y0, 4) << " to " << FormatNumber(y1, 4)
    << " m; flaps coloured by q, blue " << FormatNumber(qmin, 4) << " to red "
    << FormatNumber(qmax, 4) << "</text>\n";
  s << "<text x=\"8\" y=\"" << height_px + 32
    << "\">dashed: lease area; numbers: flap index (table per_flap)</text>\n";
  s << "</svg>\n";
  return s.str();
}

// The layout optimisation of [layout_optimise]: Ipopt from each start, the best converged
// optimum against the [layout] one (AEP e_line [Wh] at the configured PTO).
void AddLayoutOptimisation(const StudyConfig& config, const hydro::ArrayLayout& line,
                           const std::vector<hydro::BodyCharacteristics>& flap,
                           const std::vector<double>& omegas, const hydro::OccurrenceTable& table,
                           const hydro::FlapArray& one,
                           const std::vector<hydro::SystemCoefficients<double>>& single_grid,
                           double heading, double e_line, const ProgressCallback& progress,
                           Report* r) {
  const LayoutOptimiseConfig& lo = config.layout_optimise;
  opt::LayoutProblemInputs in;
  in.flap_at_omega = flap;
  in.heading_rad = heading;
  for (int i = 0; i < table.HsCount(); ++i) {
    for (int j = 0; j < table.TeCount(); ++j) {
      const double f = table.At(0, i, j);
      if (!(f > 0.0)) continue;
      in.sea_states.push_back({f, hydro::WaveSpectrum::FromEnergyPeriod(
                                      config.spectrum, table.hs.centres[i], table.te.centres[j])
                                      .Density(omegas)});
    }
  }
  in.one_flap = one;
  in.environment = config.environment;
  in.dynamics = config.dynamics;
  in.start = line;
  in.rules = config.layout;
  in.pto_min_n_m_s_rad = lo.pto_min_n_m_s_rad;
  in.pto_max_n_m_s_rad = lo.pto_max_n_m_s_rad;
  in.aep_scale_wh = e_line;
  const opt::LayoutAepProblem problem(in);
  const auto& lx = config.layout.lease_x_m;
  const double x_lo = *std::min_element(lx.begin(), lx.end());
  const double x_hi = *std::max_element(lx.begin(), lx.end());
  const int n = static_cast<int>(line.flaps.size());
  ReportTable runs{
      "layout_optimisation",
      "Ipopt (exact gradients) from each start: start 0 is the [layout] layout, start "
      "k moves alternate units along the waves by k x " +
          FormatNumber(lo.stagger_step_m) + " m",
      {"start", "status", "iterations", "evaluations", "aep_gwh", "pto_damping_n_m_s_rad",
       "max_constraint_violation", "layout_check", "wall_time_s"},
      {}};
  runs.open = true;
  int best = -1;
  double best_aep = -1.0, best_pto = 0.0;
  hydro::ArrayLayout best_layout;
  std::vector<double> best_flap_wh;
  // The starts are independent layout candidates: one block each of the job's runner (issue 17),
  // read back in start order on every process, so the optimum is the same for any rank count.
  const std::vector<std::string> solved =
      RunnerOrSerial(ProcessBlockRunner())
          .Run(
              lo.starts,
              [&](long k) {
                hydro::ArrayLayout s = line;
                for (size_t u = 0; u < s.units.size(); ++u) {
                  const double shift = (u % 2 == 0 ? 1.0 : -1.0) * k * lo.stagger_step_m;
                  s.units[u].x_m = std::clamp(line.units[u].x_m + shift, x_lo, x_hi);
                }
                return opt::EncodeSolverSummary(
                    opt::SolveWithIpopt(problem, problem.Variables(s, config.pto.damping_n_m_s_rad),
                                        config.global.ipopt));
              },
              [&](long done, long count, long, const std::string&) {
                if (progress) progress({done, count, "layout optimisation starts"});
              });
  for (int k = 0; k < lo.starts; ++k) {
    const opt::SolverSummary sum = opt::DecodeSolverSummary(solved[k]);
    std::vector<double> flap_wh;
    double aep = NAN;
    if (sum.x.size() == problem.VariableCount() && problem.FlapEnergies(sum.x, &flap_wh)) {
      aep = 0.0;
      for (double e : flap_wh) aep += e;
    }
    std::string check = "ok";
    hydro::ArrayLayout at = line;
    if (sum.x.size() == problem.VariableCount()) {
      at = problem.LayoutAt(sum.x);
      try {
        hydro::CheckArrayLayout(at, config.layout);
      } catch (const InputError& e) {
        check = e.detail();
      }
    } else {
      check = "no final point";
    }
    runs.rows.push_back(
        {std::to_string(k), sum.status, std::to_string(sum.iterations),
         std::to_string(sum.evaluations), std::isfinite(aep) ? FormatNumber(aep / 1e9, 6) : "-",
         sum.x.size() ? FormatNumber(problem.PtoAt(sum.x), 6) : "-",
         FormatNumber(sum.max_constraint_violation, 3), check, FormatNumber(sum.wall_time_s, 3)});
    if (sum.success && check == "ok" && std::isfinite(aep) && aep > best_aep) {
      best = k;
      best_aep = aep;
      best_pto = problem.PtoAt(sum.x);
      best_layout = at;
      best_flap_wh = flap_wh;
    }
  }
  r->tables.push_back(runs);
  if (best < 0) {
    // No optimum to report: the table of starts says how each ended; the headlines stay those of
    // the [layout] layout.
    std::string all;
    for (const auto& row : runs.rows) all += " " + row[1] + " (" + row[7] + ")";
    r->warnings.push_back("The layout optimisation converged from none of its " +
                          std::to_string(lo.starts) +
                          " starts to a layout that passes the layout checks (statuses:" + all +
                          "); raise ipopt.max_iterations or loosen ipopt.tolerance.");
    return;
  }
  // q of the optimum against the isolated flap with the optimum's PTO; the [layout] layout with
  // that PTO too, so the gain of the positions is apart from the gain of the PTO.
  hydro::FlapArray one_best = one;
  one_best.pto[0].damping_n_m_s_rad = best_pto;
  const double e_single_best =
      AnnualEnergyOverClimate(single_grid, omegas,
                              hydro::FixedPlatformMechanics<double>(one_best, config.environment),
                              table, config, "isolated flap at the optimum's PTO")
          .flap_wh[0];
  std::vector<double> line_wh;
  if (!problem.FlapEnergies(problem.Variables(line, best_pto), &line_wh)) {
    throw std::runtime_error("the [layout] layout with the optimum's PTO failed to solve");
  }
  double e_line_best = 0.0;
  for (double e : line_wh) e_line_best += e;
  const double q_best = hydro::InteractionFactor(best_aep, e_single_best, n);
  r->headlines.push_back(
      {"optimised_aep_gwh", best_aep / 1e9, "GWh", "array AEP of the best optimised layout"});
  r->headlines.push_back(
      {"optimised_q_array", q_best, "-", "q-factor of the best optimised layout"});
  r->headlines.push_back({"optimised_gain_percent", 100.0 * (best_aep / e_line - 1.0), "%",
                          "optimised AEP over the [layout] layout's (its PTO as configured)"});
  r->headlines.push_back({"optimised_layout_gain_percent", 100.0 * (best_aep / e_line_best - 1.0),
                          "%",
                          "optimised AEP over the [layout] layout's with the optimum's PTO (the "
                          "gain of the positions alone)"});
  r->headlines.push_back({"optimised_single_flap_aep_gwh", e_single_best / 1e9, "GWh",
                          "isolated flap's AEP with the optimum's PTO (q's reference)", false});
  r->headlines.push_back({"optimised_pto_damping_n_m_s_rad", best_pto, "N m s/rad",
                          "PTO damping of every flap at the optimum", false});
  r->headlines.push_back({"optimised_best_start", static_cast<double>(best), "-",
                          "start that reached the best optimum", false});
  ReportTable units{"optimised_units",
                    "Units of the best optimised layout (start " + std::to_string(best) + ")",
                    {"unit", "x_m", "y_m", "aep_mwh"},
                    {}};
  for (size_t u = 0; u < best_layout.units.size(); ++u) {
    double e = 0.0;
    for (int k = 0; k < n; ++k) {
      if (best_layout.flaps[k].unit == static_cast<int>(u)) e += best_flap_wh[k];
    }
    units.rows.push_back({std::to_string(u), FormatNumber(best_layout.units[u].x_m, 6),
                          FormatNumber(best_layout.units[u].y_m, 6), FormatNumber(e / 1e6, 6)});
  }
  r->tables.push_back(units);
  std::vector<double> q(n);
  for (int k = 0; k < n; ++k) q[k] = best_flap_wh[k] / e_single_best;
  r->figures.push_back({"optimised_layout",
                        "The best optimised layout in plan, flaps coloured by q-factor",
                        LayoutSvg(best_layout, config.layout, q, heading)});
  r->notes.push_back(
      "Layout optimisation: Ipopt over the units' positions and one PTO damping for every flap "
      "(bounds " +
      FormatNumber(lo.pto_min_n_m_s_rad) + "-" + FormatNumber(lo.pto_max_n_m_s_rad) +
      " N m s/rad), with exact gradients (ceres::Jet through the interaction model's implicit "
      "differentiation and the system model), subject to the lease polygon, no overlapping "
      "footprints and the minimum flap spacing; unit headings fixed. A local method: the "
      "optimum is the best of the starts, not a proven global one.");
}
}  // namespace

Report ArrayLayoutReport(const StudyConfig& config, const ProgressCallback& progress) {
  const hydro::ArrayLayout layout = hydro::BuildArrayLayout(config.layout);
  if (layout.mount == hydro::UnitMount::kFloatingPlatform) {
    // LoadStudy refuses it; a config built in code must not reach the solver either.
    throw InputError(config.file, config.LineOfKey("layout.mount"), "layout.mount",
                     "floating platforms are not solved by an array_layout study yet");
  }
  const AepConfig& ac = config.aep;
  const double heading = ac.heading_deg * kDegToRad;
  const std::vector<double> omegas = GridOmegas(ac);
  const hydro::OccurrenceTable table =
      hydro::MarginalOverDirection(hydro::ReadClimateFile(config.climate_path));

  // The flap alone, its hinge at x = 0: characteristics per frequency by the BEM.
  const DeviceModel model = BuildDeviceModel(config, 1, 0.0);
  const hydro::Mode& pitch = model.modes.front();  // the hinge pitch (device_model.h's order)
  const double radius = hydro::CircumscribingRadius(model.mesh) * kRadiusMargin;
  std::vector<hydro::BodyCharacteristics> flap;
  const auto bem_start = std::chrono::steady_clock::now();
  const long total = static_cast<long>(omegas.size()) + 2;
  const auto basis_at = [&](size_t w) {
    return hydro::MakePartialWaveBasis(omegas[w], config.environment, config.interaction.max_order,
                                       config.interaction.evanescent_modes);
  };
  // One block of the job's runner per frequency (issue 17), read back in frequency order.
  const std::vector<std::string> solved =
      RunnerOrSerial(ProcessBlockRunner())
          .Run(
              static_cast<long>(omegas.size()),
              [&](long w) {
                hydro::BemSummary s;
                const hydro::BodyCharacteristics c =
                    hydro::BodyCharacteristicsFromBem(model.mesh, {pitch}, config.environment,
                                                      basis_at(w), radius, config.bem, nullptr, &s);
                if (s.termination != hydro::Termination::kSuccess) {
                  throw std::runtime_error(
                      "BEM of the flap's characteristics at omega = " + FormatNumber(omegas[w]) +
                      " rad/s failed: " + s.BriefReport());
                }
                return EncodeCharacteristics(c);
              },
              [&](long done, long, long index, const std::string&) {
                if (progress) {
                  progress(
                      {done, total,
                       "flap characteristics omega=" + FormatNumber(omegas[index], 4) + " rad/s"});
                }
              });
  for (size_t w = 0; w < omegas.size(); ++w) {
    flap.push_back(DecodeCharacteristics(solved[w], basis_at(w)));
  }
  const double bem_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - bem_start).count();

  // The layout and the isolated flap through the interaction model, then the system model.
  const auto solve_start = std::chrono::steady_clock::now();
  if (progress) progress({total - 2, total, "interaction model and irregular AEP"});
  std::vector<hydro::ArrayBody<double>> bodies;
  for (const hydro::LayoutFlap& f : layout.flaps)
    bodies.push_back({0, f.x_m, f.y_m, f.heading_rad});
  const int n = static_cast<int>(bodies.size());
  const std::vector<hydro::SystemCoefficients<double>> array_grid =
      ArrayGrid(flap, bodies, heading);
  const std::vector<hydro::SystemCoefficients<double>> single_grid =
      ArrayGrid(flap, {hydro::ArrayBody<double>{0, 0.0, 0.0, 0.0}}, heading);
  const hydro::FlapArray one = BuildFlapArray(config, model);
  const hydro::FlapArray all = hydro::FlapArray::Uniform(n, one.flaps[0], one.pto[0]);
  const ClimateEnergy single = AnnualEnergyOverClimate(
      single_grid, omegas, hydro::FixedPlatformMechanics<double>(one, config.environment), table,
      config, "isolated flap");
  const ClimateEnergy array = AnnualEnergyOverClimate(
      array_grid, omegas, hydro::FixedPlatformMechanics<double>(all, config.environment), table,
      config, "array");
  const double solve_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - solve_start).count();
  if (progress) progress({total, total, "done"});

  const double e_single = single.flap_wh[0];
  double e_array = 0.0;
  std::vector<double> q(n);
  for (int k = 0; k < n; ++k) {
    e_array += array.flap_wh[k];
    q[k] = hydro::InteractionFactor(array.flap_wh[k], e_single, 1);
  }
  const double q_array = hydro::InteractionFactor(e_array, e_single, n);
  if (!std::isfinite(q_array)) {
    throw std::runtime_error(
        "the isolated flap's AEP is zero: no q-factor (check the climate and "
        "the PTO damping)");
  }
  const auto [q_lo, q_hi] = std::minmax_element(q.begin(), q.end());

  Report r;
  r.title = "Array of " + std::to_string(n) + " flaps at " + table.site.name;
  r.headlines = {
      {"array_aep_gwh", e_array / 1e9, "GWh", "annual mechanical energy of the whole array"},
      {"q_array", q_array, "-", "array AEP over N times the isolated flap's (interaction factor)"},
      {"flaps", static_cast<double>(n), "-", "flaps in the layout"},
      {"units", static_cast<double>(layout.units.size()), "-",
       "units (platforms or sea-bed flaps)"},
      {"single_flap_aep_gwh", e_single / 1e9, "GWh", "annual energy of the flap alone"},
      {"q_min", *q_lo, "-", "lowest q-factor of a flap"},
      {"q_max", *q_hi, "-", "highest q-factor of a flap"},
      {"bem_characteristics_time_s", bem_s, "s", "wall time of the flap's BEM characteristics",
       false},
      {"interaction_and_aep_time_s", solve_s, "s",
       "wall time of the interaction model and the irregular AEP (array and isolated flap)", false},
      {"climate_bins", static_cast<double>(array.bins), "-",
       "(Hs, Te) bins of the climate with occurrence > 0", false},
  };

  ReportTable per_flap{"per_flap",
                       "Each flap: position, annual energy and q-factor (AEP over the isolated "
                       "flap's)",
                       {"flap", "unit", "x_m", "y_m", "heading_deg", "aep_mwh", "q"},
                       {}};
  per_flap.open = true;
  for (int k = 0; k < n; ++k) {
    const hydro::LayoutFlap& f = layout.flaps[k];
    per_flap.rows.push_back({std::to_string(k), std::to_string(f.unit), FormatNumber(f.x_m),
                             FormatNumber(f.y_m), FormatNumber(f.heading_rad / kDegToRad),
                             FormatNumber(array.flap_wh[k] / 1e6, 6), FormatNumber(q[k], 6)});
  }
  ReportTable per_unit{"per_unit",
                       "Each unit: centre, annual energy of its flaps and q-factor",
                       {"unit", "x_m", "y_m", "aep_mwh", "q"},
                       {}};
  for (size_t u = 0; u < layout.units.size(); ++u) {
    double e = 0.0;
    int count = 0;
    for (int k = 0; k < n; ++k) {
      if (layout.flaps[k].unit == static_cast<int>(u)) {
        e += array.flap_wh[k];
        ++count;
      }
    }
    per_unit.rows.push_back({std::to_string(u), FormatNumber(layout.units[u].x_m),
                             FormatNumber(layout.units[u].y_m), FormatNumber(e / 1e6, 6),
                             FormatNumber(hydro::InteractionFactor(e, e_single, count), 6)});
  }
  // q against period in regular waves of kRegularAmplitude, from the same coefficients: where
  // the array gains and loses over the isolated flap.
  constexpr double kRegularAmplitude = 1.0;  // [m] (H = 2 m)
  ReportTable q_period{"q_against_period",
                       "q-factor against period in regular waves of amplitude " +
                           FormatNumber(kRegularAmplitude) +
                           " m (the array, and its lowest and highest flap)",
                       {"period_s", "q_array", "q_flap_min", "q_flap_max"},
                       {}};
  LineSeries q_line{"array", {}, {}}, q_lo_line{"lowest flap", {}, {}},
      q_hi_line{"highest flap", {}, {}};
  {
    const hydro::SystemMechanics<double> m_all =
        hydro::FixedPlatformMechanics<double>(all, config.environment);
    const hydro::SystemMechanics<double> m_one =
        hydro::FixedPlatformMechanics<double>(one, config.environment);
    for (size_t w = omegas.size(); w-- > 0;) {
      hydro::SystemSolution<double> sa, so;
      std::vector<double> ka, ko;
      const auto ra = hydro::SolveRegularSystem(array_grid[w], m_all, kRegularAmplitude, {},
                                                config.dynamics, &sa, &ka);
      const auto ro = hydro::SolveRegularSystem(single_grid[w], m_one, kRegularAmplitude, {},
                                                config.dynamics, &so, &ko);
      if (ra.termination == hydro::DynamicsTermination::kNumericalFailure ||
          ro.termination == hydro::DynamicsTermination::kNumericalFailure ||
          !(so.absorbed_power_w[0] > 0.0)) {
        continue;  // not reported: a period whose response failed has no q
      }
      double sum = 0.0, lo = 1e300, hi = -1e300;
      for (double p : sa.absorbed_power_w) {
        sum += p;
        lo = std::min(lo, p / so.absorbed_power_w[0]);
        hi = std::max(hi, p / so.absorbed_power_w[0]);
      }
      const double period = 2 * M_PI / omegas[w];
      const double qa = sum / (n * so.absorbed_power_w[0]);
      q_period.rows.push_back(
          {FormatNumber(period, 5), FormatNumber(qa, 6), FormatNumber(lo, 6), FormatNumber(hi, 6)});
      q_line.x.push_back(period);
      q_line.y.push_back(qa);
      q_lo_line.x.push_back(period);
      q_lo_line.y.push_back(lo);
      q_hi_line.x.push_back(period);
      q_hi_line.y.push_back(hi);
    }
  }
  r.tables = {per_flap, per_unit, q_period};
  r.figures.push_back({"layout", "The layout in plan, flaps coloured by q-factor",
                       LayoutSvg(layout, config.layout, q, heading)});
  r.headline_figure = "layout";
  r.figures.push_back({"q_against_period", "q-factor against period in regular waves",
                       LinePlotSvg({"q-factor against period (regular waves, amplitude " +
                                        FormatNumber(kRegularAmplitude) + " m)",
                                    "period T [s]",
                                    "q [-]",
                                    {q_line, q_lo_line, q_hi_line}})});

  r.notes.push_back(
      "Interaction model (Kagemoto & Yue 1986) built from flapfarm's BEM: the flap's diffraction "
      "transfer matrix, force transfer and radiation characteristics in partial waves up to "
      "order " +
      std::to_string(config.interaction.max_order) + " with " +
      std::to_string(config.interaction.evanescent_modes) +
      " evanescent modes, once per frequency (" + std::to_string(omegas.size()) +
      " frequencies, T " + FormatNumber(ac.irregular_period_min_s) + "-" +
      FormatNumber(ac.irregular_period_max_s) +
      " s); every flap of the layout is one body. Against the full BEM of 3 and 5 flaps the "
      "hinge coefficients agree within 1 % (tests/validation/hydro/interaction).");
  r.notes.push_back(
      std::string(layout.mount == hydro::UnitMount::kSeaBed ? "Sea-bed flaps" : "Fixed platforms") +
      ": every hinge is held still and the platform's hull is not modelled (it neither diffracts "
      "nor radiates); the flaps are [flap]'s, hinge " +
      FormatNumber(config.flap.hinge_depth_m) +
      " m deep, whatever the mount. Floating platforms "
      "are refused for now.");
  r.notes.push_back(
      "AEP: mechanical power absorbed by the PTO (damping " +
      FormatNumber(config.pto.damping_n_m_s_rad) + " N m s/rad, stiffness " +
      FormatNumber(config.pto.stiffness_n_m_rad) +
      " N m/rad on every flap), no rated-power cap, in irregular long-crested seas (" +
      ToString(config.spectrum.kind) + " spectrum of each bin's Hs and Te) from one heading (" +
      FormatNumber(ac.heading_deg) +
      " deg) over the site's whole climate with its directions summed (the occurrence marginal "
      "over direction); quadratic drag by stochastic linearisation " +
      (config.dynamics.drag ? std::string("(on)") : std::string("(off)")) + ".");
  if (array.max_iteration_bins + single.max_iteration_bins > 0) {
    r.warnings.push_back(std::to_string(array.max_iteration_bins + single.max_iteration_bins) +
                         " sea-state bins did not bring the drag linearisation within its "
                         "tolerance; their power is still counted.");
  }
  if (config.layout_optimise.starts > 0) {
    AddLayoutOptimisation(config, layout, flap, omegas, table, one, single_grid, heading, e_array,
                          progress, &r);
  }
  r.notes.push_back(
      "The flap's characteristics are recomputed on every run (they are not in the "
      "BEM block cache yet).");
  return r;
}

}  // namespace flapfarm::studies
