#include "hydro/bem/influence_matrix.h"

#include <omp.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>

#include "base/check.h"
#include "hydro/green/rankine_panel.h"

namespace flapfarm::hydro {
namespace {

using Complex = std::complex<double>;
constexpr double kInv4Pi = 0.25 / M_PI;

struct GaussRule {
  std::vector<double> x, w;  // on [-1, 1]
};

GaussRule Gauss(int n) {
  GaussRule r;
  switch (n) {
    case 1:
      r.x = {0.0};
      r.w = {2.0};
      break;
    case 2:
      r.x = {-0.5773502691896257, 0.5773502691896257};
      r.w = {1.0, 1.0};
      break;
    case 3:
      r.x = {-0.7745966692414834, 0.0, 0.7745966692414834};
      r.w = {0.5555555555555556, 0.8888888888888888, 0.5555555555555556};
      break;
    default:
      r.x = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
      r.w = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
      break;
  }
  return r;
}

// The flat panel the method integrates over: the vertices projected onto the plane through the
// centroid normal to the panel normal. A warped quad (four vertices of a curved surface are not
// coplanar) would otherwise leave the collocation point off its own panel's plane.
std::array<Eigen::Vector3d, 4> FlatVertices(const Panel& p) {
  std::array<Eigen::Vector3d, 4> v;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d& w = p.vertices[k];
    v[k] = w - (w - p.centroid).dot(p.normal) * p.normal;
  }
  return v;
}

// Points and weights (sum 1) of an order x order Gauss rule on the bilinear map of a flat quad
// (a triangle repeats its third vertex).
void PanelRule(const std::array<Eigen::Vector3d, 4>& v, const GaussRule& rule,
               std::vector<Eigen::Vector3d>* points, std::vector<double>* weights) {
  points->clear();
  weights->clear();
  for (size_t a = 0; a < rule.x.size(); ++a) {
    for (size_t b = 0; b < rule.x.size(); ++b) {
      const double u = rule.x[a], t = rule.x[b];
      points->push_back(0.25 * ((1 - u) * (1 - t) * v[0] + (1 + u) * (1 - t) * v[1] +
                                (1 + u) * (1 + t) * v[2] + (1 - u) * (1 + t) * v[3]));
      const Eigen::Vector3d du = 0.25 * ((1 - t) * (v[1] - v[0]) + (1 + t) * (v[2] - v[3]));
      const Eigen::Vector3d dt = 0.25 * ((1 - u) * (v[3] - v[0]) + (1 + u) * (v[2] - v[1]));
      weights->push_back(rule.w[a] * rule.w[b] * du.cross(dt).norm());
    }
  }
  double sum = 0.0;
  for (double w : *weights) sum += w;
  for (double& w : *weights) w /= sum;
}

// A source panel prepared once per column: vertices, its mirror image in every image plane,
// quadrature points for the wave part.
struct Source {
  std::array<Eigen::Vector3d, 4> v;
  int count = 4;
  Eigen::Vector3d centroid;
  Eigen::Vector3d normal;
  bool lid = false;
  double area = 0.0;
  double diameter = 0.0;
  std::vector<Eigen::Vector3d> qp;  // near-field wave quadrature points
  std::vector<double> qw;           // and weights (sum = area)
};

// The source panel p reflected by x -> mirror .* x + offset (mirror's entries +-1).
Source MakeSource(const Panel& p, const Eigen::Vector3d& mirror, const GaussRule& rule,
                  const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
  Source s;
  s.count = p.vertex_count;
  const std::array<Eigen::Vector3d, 4> flat = FlatVertices(p);
  for (int k = 0; k < 4; ++k) s.v[k] = flat[k].cwiseProduct(mirror) + offset;
  s.centroid = p.centroid.cwiseProduct(mirror) + offset;
  s.normal = p.normal.cwiseProduct(mirror);
  s.lid = p.is_lid;
  s.area = p.area;
  s.diameter =
      std::max((p.vertices[2] - p.vertices[0]).norm(), (p.vertices[3] - p.vertices[1]).norm());
  // Bilinear map of the quad (a triangle repeats its third vertex), Jacobian from the map.
  for (size_t a = 0; a < rule.x.size(); ++a) {
    for (size_t b = 0; b < rule.x.size(); ++b) {
      const double u = rule.x[a], t = rule.x[b];
      const Eigen::Vector3d q = 0.25 * ((1 - u) * (1 - t) * s.v[0] + (1 + u) * (1 - t) * s.v[1] +
                                        (1 + u) * (1 + t) * s.v[2] + (1 - u) * (1 + t) * s.v[3]);
      const Eigen::Vector3d du = 0.25 * ((1 - t) * (s.v[1] - s.v[0]) + (1 + t) * (s.v[2] - s.v[3]));
      const Eigen::Vector3d dt = 0.25 * ((1 - u) * (s.v[3] - s.v[0]) + (1 + u) * (s.v[2] - s.v[1]));
      s.qp.push_back(q);
      s.qw.push_back(rule.w[a] * rule.w[b] * du.cross(dt).norm());
    }
  }
  // Rescale so the weights sum to the panel's area exactly (warped quads).
  double sum = 0.0;
  for (double w : s.qw) sum += w;
  for (double& w : s.qw) w *= s.area / sum;
  return s;
}

// Rankine integral of 1/|x - xi| over a source polygon `v` and its gradient at the target
// centroid x, exact within near_factor diameters (`self`: x is the polygon's own centroid, where
// the principal value of the gradient's normal part is zero) and one-point beyond. Within
// flux_factor diameters the gradient is instead the mean over the target panel's rule (points,
// weights summing to 1) when `smooth` (the two panels meet at a small angle): the flux test of
// flux_test_factor (influence_matrix.h).
void AddRankine(const std::array<Eigen::Vector3d, 4>& v, int count, const Eigen::Vector3d& c,
                double area, double diameter, const Eigen::Vector3d& x,
                const std::vector<Eigen::Vector3d>& target_points,
                const std::vector<double>& target_weights, double coefficient, double near_factor,
                double flux_factor, bool smooth, bool self, double* value,
                Eigen::Vector3d* gradient) {
  const Eigen::Vector3d d = x - c;
  const double r = d.norm();
  const bool tested = smooth && r < flux_factor * diameter;
  if (self || r < near_factor * diameter) {
    const PanelIntegral p = RankinePanelIntegral(v.data(), count, x);
    *value += coefficient * p.value;
    if (!self && !tested) *gradient += coefficient * p.gradient;
  } else {
    *value += coefficient * area / r;
    if (!tested) *gradient -= coefficient * area / (r * r * r) * d;
  }
  if (tested && !self) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (size_t q = 0; q < target_points.size(); ++q) {
      mean += target_weights[q] * RankinePanelIntegral(v.data(), count, target_points[q]).gradient;
    }
    *gradient += coefficient * mean;
  }
}

}  // namespace

namespace {

// Per-call data shared by the columns: target rules of the flux test, the Green function's images.
struct Context {
  const std::vector<const Panel*>* panels = nullptr;
  const GreenFunction* green = nullptr;
  const InfluenceOptions* options = nullptr;
  GaussRule rule;
  double cos_smooth = 1.0;
  std::vector<std::vector<Eigen::Vector3d>> target_points;
  std::vector<std::vector<double>> target_weights;
};

Context MakeContext(const std::vector<const Panel*>& panels, const GreenFunction& green,
                    const InfluenceOptions& options) {
  Context c;
  c.panels = &panels;
  c.green = &green;
  c.options = &options;
  c.rule = Gauss(options.wave_quadrature_order);
  c.cos_smooth = std::cos(options.flux_test_max_angle_deg * M_PI / 180.0);
  const int n = static_cast<int>(panels.size());
  c.target_points.resize(n);
  c.target_weights.resize(n);
  if (options.flux_test_factor > 0.0 && options.include_rankine) {
    const GaussRule target_rule = Gauss(options.flux_test_order);
    for (int i = 0; i < n; ++i) {
      PanelRule(FlatVertices(*panels[i]), target_rule, &c.target_points[i], &c.target_weights[i]);
    }
  }
  return c;
}

// The integral of G over source copy `src` at target panel i's centroid, and its gradient
// (without the -1/4 pi factor). `self`: src is target i itself.
void Influence(const Context& ctx, const Source& src, int i, bool self, Complex* value,
               Eigen::Vector3cd* gradient, bool wave = true) {
  const InfluenceOptions& options = *ctx.options;
  const Panel& target = *(*ctx.panels)[i];
  const Eigen::Vector3d& x = target.centroid;
  double rv = 0.0;
  Eigen::Vector3d rg = Eigen::Vector3d::Zero();
  if (options.include_rankine) {
    AddRankine(src.v, src.count, src.centroid, src.area, src.diameter, x, ctx.target_points[i],
               ctx.target_weights[i], 1.0, options.rankine_near_factor, options.flux_test_factor,
               src.lid || target.normal.dot(src.normal) > ctx.cos_smooth, self, &rv, &rg);
    for (const GreenFunction::Image& im : ctx.green->Images()) {
      std::array<Eigen::Vector3d, 4> iv;
      for (int k = 0; k < 4; ++k) {
        iv[k] = Eigen::Vector3d(src.v[k].x(), src.v[k].y(), im.z_sign * src.v[k].z() + im.z_shift);
      }
      const Eigen::Vector3d ic(src.centroid.x(), src.centroid.y(),
                               im.z_sign * src.centroid.z() + im.z_shift);
      const Eigen::Vector3d in(src.normal.x(), src.normal.y(), im.z_sign * src.normal.z());
      AddRankine(iv, src.count, ic, src.area, src.diameter, x, ctx.target_points[i],
                 ctx.target_weights[i], im.coefficient, options.rankine_near_factor,
                 options.flux_test_factor, src.lid || target.normal.dot(in) > ctx.cos_smooth, false,
                 &rv, &rg);
    }
  }
  Complex wv = 0.0;
  Eigen::Vector3cd wg = Eigen::Vector3cd::Zero();
  if (options.include_wave && wave) {
    // Wave part: near the free-surface image, a Gauss rule; else one point.
    const Eigen::Vector3d mirror_c(src.centroid.x(), src.centroid.y(), -src.centroid.z());
    if ((x - mirror_c).norm() < options.wave_near_factor * src.diameter) {
      for (size_t q = 0; q < src.qp.size(); ++q) {
        Complex w;
        Eigen::Vector3cd g;
        ctx.green->WavePart(x, src.qp[q], &w, &g);
        wv += src.qw[q] * w;
        wg += src.qw[q] * g;
      }
    } else {
      ctx.green->WavePart(x, src.centroid, &wv, &wg);
      wv *= src.area;
      wg *= src.area;
    }
  }
  *value = rv + wv;
  *gradient = rg.cast<Complex>() + wg;
}

void Store(const Context& ctx, int i, int j, const Complex& value, const Eigen::Vector3cd& gradient,
           bool diagonal, Eigen::MatrixXcd* s, Eigen::MatrixXcd* d) {
  const Panel& target = *(*ctx.panels)[i];
  (*s)(i, j) = -kInv4Pi * value;
  (*d)(i, j) = -kInv4Pi * (target.normal.cast<Complex>().dot(gradient));
  if (diagonal && ctx.options->include_rankine) (*d)(i, j) += 0.5;
}

const Eigen::Vector3d kIdentity(1, 1, 1), kMirrorY(1, -1, 1), kMirrorX(-1, 1, 1),
    kMirrorXY(-1, -1, 1);

// True when entry (i, j) is copied from the original panels' entry rather than computed.
bool IsCopied(const PanelCopies* copies, int i, int j) {
  return copies != nullptr && copies->group[i] >= 0 && copies->group[i] == copies->group[j];
}

// Fills the copied entries of *m from the computed ones.
// Columns on `threads` threads: an entry copied is never an original (group < 0 there), so no
// task reads what another writes.
void FillCopies(const PanelCopies* copies, int threads, Eigen::MatrixXcd* m) {
  if (copies == nullptr) return;
  const int n = static_cast<int>(m->rows());
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (int j = 0; j < n; ++j) {
    if (copies->group[j] < 0) continue;
    for (int i = 0; i < n; ++i) {
      if (IsCopied(copies, i, j)) (*m)(i, j) = (*m)(copies->original[i], copies->original[j]);
    }
  }
}

bool Near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tolerance) {
  return (a - b).cwiseAbs().maxCoeff() <= tolerance;
}

// True when q is p moved by offset (within tolerance [m]).
bool IsTranslate(const Panel& p, const Panel& q, const Eigen::Vector3d& offset, double tolerance) {
  if (p.vertex_count != q.vertex_count || p.is_lid != q.is_lid) return false;
  if (std::fabs(p.area - q.area) > 1e-9 * p.area) return false;
  if (!Near(p.normal, q.normal, 1e-12)) return false;
  if (!Near(p.centroid + offset, q.centroid, tolerance)) return false;
  for (int k = 0; k < 4; ++k) {
    if (!Near(p.vertices[k] + offset, q.vertices[k], tolerance)) return false;
  }
  return true;
}

}  // namespace

int PanelCopies::CopiedPanelCount() const {
  int count = 0;
  for (int g : group) count += g >= 0 ? 1 : 0;
  return count;
}

PanelCopies FindTranslatedCopies(const std::vector<const Panel*>& panels,
                                 const std::vector<int>& body, bool x_only, double tolerance_m) {
  FLAPFARM_CHECK(panels.size() == body.size());
  const int n = static_cast<int>(panels.size());
  PanelCopies copies;
  copies.original.assign(n, -1);
  copies.group.assign(n, -1);
  // Panels of each body, in order (a body's panels need not be contiguous: lids come last).
  std::vector<int> bodies;
  std::vector<std::vector<int>> members;
  for (int i = 0; i < n; ++i) {
    const auto it = std::find(bodies.begin(), bodies.end(), body[i]);
    if (it == bodies.end()) {
      bodies.push_back(body[i]);
      members.push_back({i});
    } else {
      members[it - bodies.begin()].push_back(i);
    }
  }
  std::vector<bool> is_copy(bodies.size(), false);
  for (size_t b = 1; b < bodies.size(); ++b) {
    for (size_t a = 0; a < b; ++a) {
      if (is_copy[a] || members[a].size() != members[b].size()) continue;
      const Eigen::Vector3d offset =
          panels[members[b][0]]->centroid - panels[members[a][0]]->centroid;
      if (std::fabs(offset.z()) > tolerance_m) continue;
      if (x_only && std::fabs(offset.y()) > tolerance_m) continue;
      bool same = true;
      for (size_t k = 0; k < members[a].size() && same; ++k) {
        same = IsTranslate(*panels[members[a][k]], *panels[members[b][k]], offset, tolerance_m);
      }
      if (!same) continue;
      is_copy[b] = true;
      for (size_t k = 0; k < members[a].size(); ++k) {
        copies.original[members[b][k]] = members[a][k];
        copies.group[members[b][k]] = static_cast<int>(b);
      }
      break;
    }
  }
  return copies;
}

void AddRankinePart(const Eigen::MatrixXd& rankine, int threads, Eigen::MatrixXcd* m) {
  FLAPFARM_CHECK(rankine.rows() == m->rows() && rankine.cols() == m->cols());
  const int n = static_cast<int>(m->cols());
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (int j = 0; j < n; ++j) m->col(j).real() += rankine.col(j);
}

void AssembleInfluenceMatrices(const std::vector<const Panel*>& panels, const GreenFunction& green,
                               const InfluenceOptions& options, int mirror_sign,
                               const PanelCopies* copies, Eigen::MatrixXcd* s,
                               Eigen::MatrixXcd* d) {
  FLAPFARM_CHECK(mirror_sign >= -1 && mirror_sign <= 1);
  const int n = static_cast<int>(panels.size());
  s->resize(n, n);
  d->resize(n, n);
  const Context ctx = MakeContext(panels, green, options);
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  // Reciprocity of the wave part (GreenFunction::WavePartPair): where both (i, j) and (j, i)
  // take the one-point rule, one evaluation at the two centroids gives both; column j's task
  // writes both entries for i > j, column i's task skips its row j.
  const bool pair_wave = mirror_sign == 0 && options.include_wave;
  std::vector<Source> sources(pair_wave ? n : 0);
  if (pair_wave) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (int j = 0; j < n; ++j) sources[j] = MakeSource(*panels[j], kIdentity, ctx.rule);
  }
  const auto one_point_both_ways = [&](int i, int j) {
    const Eigen::Vector3d& ci = sources[i].centroid;
    const Eigen::Vector3d& cj = sources[j].centroid;
    const Eigen::Vector3d image_distance(ci.x() - cj.x(), ci.y() - cj.y(), ci.z() + cj.z());
    return !(image_distance.norm() <
             options.wave_near_factor * std::max(sources[i].diameter, sources[j].diameter));
  };
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads)
  for (int j = 0; j < n; ++j) {
    const Source direct = pair_wave ? sources[j] : MakeSource(*panels[j], kIdentity, ctx.rule);
    Source mirror;
    if (mirror_sign != 0) mirror = MakeSource(*panels[j], kMirrorY, ctx.rule);
    for (int i = 0; i < n; ++i) {
      if (IsCopied(copies, i, j)) continue;
      const bool paired = pair_wave && i != j && one_point_both_ways(i, j);
      if (paired && i < j) continue;  // written by column i's task
      Complex value;
      Eigen::Vector3cd gradient;
      if (paired) {
        Complex w;
        Eigen::Vector3cd gx, gxi;
        green.WavePartPair(sources[i].centroid, direct.centroid, &w, &gx, &gxi);
        Influence(ctx, direct, i, false, &value, &gradient, false);
        Store(ctx, i, j, value + direct.area * w, gradient + direct.area * gx, false, s, d);
        Influence(ctx, sources[i], j, false, &value, &gradient, false);
        Store(ctx, j, i, value + sources[i].area * w, gradient + sources[i].area * gxi, false, s,
              d);
        continue;
      }
      Influence(ctx, direct, i, i == j, &value, &gradient);
      if (mirror_sign != 0) {
        Complex mv;
        Eigen::Vector3cd mg;
        Influence(ctx, mirror, i, false, &mv, &mg);
        value += double(mirror_sign) * mv;
        gradient += double(mirror_sign) * mg;
      }
      Store(ctx, i, j, value, gradient, i == j, s, d);
    }
  }
  FillCopies(copies, threads, s);
  FillCopies(copies, threads, d);
}

void AssembleSymmetricInfluenceMatrices(const std::vector<const Panel*>& panels,
                                        const GreenFunction& green, const InfluenceOptions& options,
                                        const PanelCopies* copies, Eigen::MatrixXcd* s_symmetric,
                                        Eigen::MatrixXcd* d_symmetric,
                                        Eigen::MatrixXcd* s_antisymmetric,
                                        Eigen::MatrixXcd* d_antisymmetric) {
  const int n = static_cast<int>(panels.size());
  for (Eigen::MatrixXcd* m : {s_symmetric, d_symmetric, s_antisymmetric, d_antisymmetric}) {
    m->resize(n, n);
  }
  const Context ctx = MakeContext(panels, green, options);
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads)
  for (int j = 0; j < n; ++j) {
    const Source direct = MakeSource(*panels[j], kIdentity, ctx.rule);
    const Source mirror = MakeSource(*panels[j], kMirrorY, ctx.rule);
    for (int i = 0; i < n; ++i) {
      if (IsCopied(copies, i, j)) continue;
      Complex dv, mv;
      Eigen::Vector3cd dg, mg;
      Influence(ctx, direct, i, i == j, &dv, &dg);
      Influence(ctx, mirror, i, false, &mv, &mg);
      Store(ctx, i, j, dv + mv, dg + mg, i == j, s_symmetric, d_symmetric);
      Store(ctx, i, j, dv - mv, dg - mg, i == j, s_antisymmetric, d_antisymmetric);
    }
  }
  for (Eigen::MatrixXcd* m : {s_symmetric, d_symmetric, s_antisymmetric, d_antisymmetric}) {
    FillCopies(copies, threads, m);
  }
}

void AssembleQuarterInfluenceMatrices(const std::vector<const Panel*>& panels,
                                      const GreenFunction& green, const InfluenceOptions& options,
                                      double x_plane, std::array<Eigen::MatrixXcd, 4>* s,
                                      std::array<Eigen::MatrixXcd, 4>* d) {
  const int n = static_cast<int>(panels.size());
  for (int k = 0; k < 4; ++k) {
    (*s)[k].resize(n, n);
    (*d)[k].resize(n, n);
  }
  const Context ctx = MakeContext(panels, green, options);
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  const Eigen::Vector3d shift(2.0 * x_plane, 0.0, 0.0);  // x -> 2 x_plane - x
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads)
  for (int j = 0; j < n; ++j) {
    const Source direct = MakeSource(*panels[j], kIdentity, ctx.rule);
    const Source mirror_y = MakeSource(*panels[j], kMirrorY, ctx.rule);
    const Source mirror_x = MakeSource(*panels[j], kMirrorX, ctx.rule, shift);
    const Source mirror_xy = MakeSource(*panels[j], kMirrorXY, ctx.rule, shift);
    for (int i = 0; i < n; ++i) {
      Complex v0, vy, vx, vxy;
      Eigen::Vector3cd g0, gy, gx, gxy;
      Influence(ctx, direct, i, i == j, &v0, &g0);
      Influence(ctx, mirror_y, i, false, &vy, &gy);
      Influence(ctx, mirror_x, i, false, &vx, &gx);
      Influence(ctx, mirror_xy, i, false, &vxy, &gxy);
      // k = (y sign is -) + 2 (x sign is -).
      const Complex a = v0 + vy, b = v0 - vy, c = vx + vxy, e = vx - vxy;
      const Eigen::Vector3cd ga = g0 + gy, gb = g0 - gy, gc = gx + gxy, ge = gx - gxy;
      Store(ctx, i, j, a + c, ga + gc, i == j, &(*s)[0], &(*d)[0]);
      Store(ctx, i, j, b + e, gb + ge, i == j, &(*s)[1], &(*d)[1]);
      Store(ctx, i, j, a - c, ga - gc, i == j, &(*s)[2], &(*d)[2]);
      Store(ctx, i, j, b - e, gb - ge, i == j, &(*s)[3], &(*d)[3]);
    }
  }
}

struct InfluenceEntries::Impl {
  Context ctx;
  std::vector<Source> sources;
};

InfluenceEntries::InfluenceEntries(const std::vector<const Panel*>& panels,
                                   const GreenFunction& green, const InfluenceOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->ctx = MakeContext(panels, green, options);
  impl_->sources.reserve(panels.size());
  for (const Panel* p : panels)
    impl_->sources.push_back(MakeSource(*p, kIdentity, impl_->ctx.rule));
}

InfluenceEntries::~InfluenceEntries() = default;

void InfluenceEntries::Entry(int i, int j, Complex* s, Complex* d) const {
  const Context& ctx = impl_->ctx;
  Complex value;
  Eigen::Vector3cd gradient;
  Influence(ctx, impl_->sources[j], i, i == j, &value, &gradient);
  const Panel& target = *(*ctx.panels)[i];
  *s = -kInv4Pi * value;
  *d = -kInv4Pi * (target.normal.cast<Complex>().dot(gradient));
  if (i == j && ctx.options->include_rankine) *d += 0.5;
}

void InfluenceEntries::Block(const std::vector<int>& rows, const std::vector<int>& cols,
                             Eigen::MatrixXcd* s, Eigen::MatrixXcd* d) const {
  const int m = static_cast<int>(rows.size()), n = static_cast<int>(cols.size());
  s->resize(m, n);
  d->resize(m, n);
  for (int b = 0; b < n; ++b) {
    for (int a = 0; a < m; ++a) Entry(rows[a], cols[b], &(*s)(a, b), &(*d)(a, b));
  }
}

}  // namespace flapfarm::hydro
