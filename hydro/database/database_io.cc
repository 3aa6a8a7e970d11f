#include "hydro/database/database_io.h"

#include <netcdf.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "base/error.h"
#include "base/version.h"
#include "hydro/database/impulse_response.h"
#include "hydro/database/netcdf_guard.h"
#include "hydro/database/wamit_out_reader.h"
#include "hydro/database/wamit_writer.h"
#include "hydro/waves/dispersion.h"

namespace flapfarm::hydro {

namespace {

namespace fs = std::filesystem;

constexpr const char* kFlapfarmFormat = "flapfarm_hydro_database";
constexpr int kFormatVersion = 1;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// A netCDF file or group handle with error checks that name the file.
class Nc {
 public:
  static Nc Create(const std::string& path, int mode) {
    Nc f(path);
    f.Check(nc_create(path.c_str(), NC_CLOBBER | mode, &f.id_), "create");
    f.owner_ = true;
    return f;
  }
  static Nc Open(const std::string& path) {
    Nc f(path);
    GuardNetcdfFile(path);  // the libraries crash on some corrupt files (netcdf_guard.h)
    f.Check(nc_open(path.c_str(), NC_NOWRITE, &f.id_), "open");
    f.owner_ = true;
    return f;
  }
  Nc(Nc&& o) noexcept : path_(o.path_), id_(o.id_), owner_(o.owner_) { o.owner_ = false; }
  Nc(const Nc&) = delete;
  ~Nc() {
    if (owner_) nc_close(id_);
  }
  void Close() {
    if (owner_) Check(nc_close(id_), "close");
    owner_ = false;
  }
  int id() const { return id_; }
  const std::string& path() const { return path_; }

  void Check(int status, const std::string& what) const {
    if (status != NC_NOERR) {
      const bool damaged = status == NC_EHDFERR || status == NC_ENOTNC || status == NC_ETRUNC;
      throw InputError(path_, 0, what,
                       what + ": " + nc_strerror(status) +
                           (damaged ? " (the file is truncated or corrupt)" : ""));
    }
  }
  // A child group (created when writing); nested paths "a/b".
  Nc Group(const std::string& name, bool create) const {
    Nc g(path_);
    g.id_ = id_;
    std::stringstream s(name);
    std::string part;
    while (std::getline(s, part, '/')) {
      int child = 0;
      if (nc_inq_grp_ncid(g.id_, part.c_str(), &child) != NC_NOERR) {
        if (!create) throw InputError(path_, 0, name, "no group '" + name + "' in the file");
        Check(nc_def_grp(g.id_, part.c_str(), &child), "define group " + part);
      }
      g.id_ = child;
    }
    return g;
  }
  bool HasGroup(const std::string& name) const {
    int child = 0;
    return nc_inq_grp_ncid(id_, name.c_str(), &child) == NC_NOERR;
  }
  int Dim(const std::string& name, size_t length) const {
    int d = 0;
    Check(nc_def_dim(id_, name.c_str(), length, &d), "define dimension " + name);
    return d;
  }
  int DimId(const std::string& name) const {
    int d = 0;
    Check(nc_inq_dimid(id_, name.c_str(), &d), "dimension " + name);
    return d;
  }
  size_t DimLength(const std::string& name) const {
    size_t n = 0;
    Check(nc_inq_dimlen(id_, DimId(name), &n), "dimension " + name);
    return n;
  }
  int Var(const std::string& name, nc_type type, const std::vector<int>& dims) const {
    int v = 0;
    Check(nc_def_var(id_, name.c_str(), type, static_cast<int>(dims.size()), dims.data(), &v),
          "define variable " + name);
    return v;
  }
  bool HasVar(const std::string& name) const {
    int v = 0;
    return nc_inq_varid(id_, name.c_str(), &v) == NC_NOERR;
  }
  int VarId(const std::string& name) const {
    int v = 0;
    Check(nc_inq_varid(id_, name.c_str(), &v), "variable " + name);
    return v;
  }
  void Text(int var, const std::string& name, const std::string& value) const {
    Check(nc_put_att_text(id_, var, name.c_str(), value.size(), value.c_str()),
          "attribute " + name);
  }
  // _FillValue = NaN, as xarray writes it on every float variable of Capytaine's files.
  void FillNaN(int var) const {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Check(nc_put_att_double(id_, var, "_FillValue", NC_DOUBLE, 1, &nan), "attribute _FillValue");
  }
  void Int(int var, const std::string& name, int value) const {
    Check(nc_put_att_int(id_, var, name.c_str(), NC_INT, 1, &value), "attribute " + name);
  }
  bool HasAtt(int var, const std::string& name) const {
    size_t len = 0;
    return nc_inq_attlen(id_, var, name.c_str(), &len) == NC_NOERR;
  }
  std::string GetText(int var, const std::string& name) const {
    size_t len = 0;
    Check(nc_inq_attlen(id_, var, name.c_str(), &len), "attribute " + name);
    std::string s(len, '\0');
    Check(nc_get_att_text(id_, var, name.c_str(), s.data()), "attribute " + name);
    return s;
  }
  int GetInt(int var, const std::string& name) const {
    int v = 0;
    Check(nc_get_att_int(id_, var, name.c_str(), &v), "attribute " + name);
    return v;
  }
  void Put(int var, const std::vector<double>& data) const {
    Check(nc_put_var_double(id_, var, data.data()), "write variable");
  }
  void PutInts(int var, const std::vector<int>& data) const {
    Check(nc_put_var_int(id_, var, data.data()), "write variable");
  }
  // Dimension names of a variable, outermost first.
  std::vector<std::string> VarDims(const std::string& name) const {
    const int v = VarId(name);
    int nd = 0;
    Check(nc_inq_varndims(id_, v, &nd), "variable " + name);
    std::vector<int> ids(nd);
    Check(nc_inq_vardimid(id_, v, ids.data()), "variable " + name);
    std::vector<std::string> out;
    for (int d : ids) {
      char buf[NC_MAX_NAME + 1];
      Check(nc_inq_dimname(id_, d, buf), "dimension of " + name);
      out.push_back(buf);
    }
    return out;
  }
  std::vector<size_t> VarShape(const std::string& name) const {
    const int v = VarId(name);
    int nd = 0;
    Check(nc_inq_varndims(id_, v, &nd), "variable " + name);
    std::vector<int> ids(nd);
    Check(nc_inq_vardimid(id_, v, ids.data()), "variable " + name);
    std::vector<size_t> out;
    for (int d : ids) {
      size_t n = 0;
      Check(nc_inq_dimlen(id_, d, &n), "dimension of " + name);
      out.push_back(n);
    }
    return out;
  }
  std::vector<double> Get(const std::string& name) const {
    const std::vector<size_t> shape = VarShape(name);
    size_t n = 1;
    for (size_t s : shape) n *= s;
    std::vector<double> data(n);
    Check(nc_get_var_double(id_, VarId(name), data.data()), "read variable " + name);
    return data;
  }
  double GetScalar(const std::string& name) const {
    const std::vector<double> v = Get(name);
    if (v.size() != 1) throw InputError(path_, 0, name, "expected one value in " + name);
    return v[0];
  }
  std::vector<int> GetInts(const std::string& name) const {
    const std::vector<size_t> shape = VarShape(name);
    size_t n = 1;
    for (size_t s : shape) n *= s;
    std::vector<int> data(n);
    Check(nc_get_var_int(id_, VarId(name), data.data()), "read variable " + name);
    return data;
  }
  // A (count x length) char variable as strings, trailing NULs and spaces dropped.
  std::vector<std::string> GetStrings(const std::string& name) const {
    const std::vector<size_t> shape = VarShape(name);
    const size_t len = shape.empty() ? 1 : shape.back();
    size_t count = 1;
    for (size_t i = 0; i + 1 < shape.size(); ++i) count *= shape[i];
    std::string buf(count * len, '\0');
    Check(nc_get_var_text(id_, VarId(name), buf.data()), "read variable " + name);
    std::vector<std::string> out;
    for (size_t i = 0; i < count; ++i) {
      std::string s = buf.substr(i * len, len);
      s = s.substr(0, s.find('\0'));
      while (!s.empty() && s.back() == ' ') s.pop_back();
      out.push_back(s);
    }
    return out;
  }
  void PutStrings(int var, const std::vector<std::string>& values, size_t len) const {
    std::string buf(values.size() * len, '\0');
    for (size_t i = 0; i < values.size(); ++i) {
      buf.replace(i * len, std::min(len, values[i].size()), values[i].substr(0, len));
    }
    Check(nc_put_var_text(id_, var, buf.data()), "write strings");
  }

 private:
  explicit Nc(std::string path) : path_(std::move(path)) {}
  std::string path_;
  int id_ = -1;
  bool owner_ = false;
};

// Reads a variable and indexes it by named dimensions in any stored order.
class Array {
 public:
  Array(const Nc& f, const std::string& name, const std::vector<std::string>& order)
      : data_(f.Get(name)) {
    const std::vector<std::string> dims = f.VarDims(name);
    const std::vector<size_t> shape = f.VarShape(name);
    if (dims.size() != order.size()) {
      throw InputError(f.path(), 0, name,
                       name + " has " + std::to_string(dims.size()) + " dimensions, expected " +
                           std::to_string(order.size()));
    }
    std::vector<size_t> stored_stride(dims.size(), 1);
    for (int k = static_cast<int>(dims.size()) - 2; k >= 0; --k) {
      stored_stride[k] = stored_stride[k + 1] * shape[k + 1];
    }
    for (const std::string& want : order) {
      const auto it = std::find(dims.begin(), dims.end(), want);
      if (it == dims.end()) {
        throw InputError(f.path(), 0, name, name + " has no dimension '" + want + "'");
      }
      stride_.push_back(stored_stride[it - dims.begin()]);
    }
  }
  double operator()(std::initializer_list<size_t> index) const {
    size_t offset = 0, k = 0;
    for (size_t i : index) offset += i * stride_[k++];
    return data_[offset];
  }

 private:
  std::vector<double> data_;
  std::vector<size_t> stride_;
};

size_t MaxLength(const std::vector<std::string>& names) {
  size_t n = 1;
  for (const std::string& s : names) n = std::max(n, s.size());
  return n;
}

// Capytaine's rigid dof names.
const char* const kRigidLower[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
const char* const kRigidUpper[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};

std::string ToCapytaineDof(const std::string& name) {
  const size_t sep = name.rfind("__");
  if (sep == std::string::npos) return name;
  const std::string dof = name.substr(sep + 2);
  for (int k = 0; k < 6; ++k) {
    if (dof == kRigidLower[k]) return name.substr(0, sep + 2) + kRigidUpper[k];
  }
  return name;
}

std::string FromCapytaineDof(const std::string& name) {
  const size_t sep = name.rfind("__");
  if (sep == std::string::npos) return name;
  const std::string dof = name.substr(sep + 2);
  for (int k = 0; k < 6; ++k) {
    if (dof == kRigidUpper[k]) return name.substr(0, sep + 2) + kRigidLower[k];
  }
  return name;
}

std::string WriterVersion() { return Version() + " (" + SourceRevision() + ")"; }

const GeometryData& OneGeometry(const LayoutDatabase& db, int geometry, const std::string& path) {
  if (geometry < 0) {
    if (db.geometries.size() != 1) {
      throw InputError(path, 0, "geometry",
                       "this format holds one geometry; the database has " +
                           std::to_string(db.geometries.size()) + ", choose one");
    }
    geometry = 0;
  }
  if (geometry >= db.GeometryCount()) {
    throw InputError(path, 0, "geometry", "geometry " + std::to_string(geometry) + " not found");
  }
  return db.geometries[geometry];
}

// An M x M matrix or NaN when empty, appended to `out`.
void AppendMatrix(const Eigen::MatrixXd& m, long nm, std::vector<double>* out) {
  for (long i = 0; i < nm; ++i) {
    for (long j = 0; j < nm; ++j) out->push_back(m.size() == 0 ? kNaN : m(i, j));
  }
}

Eigen::MatrixXd MatrixOrEmpty(const std::vector<double>& v, size_t offset, long nm) {
  Eigen::MatrixXd m(nm, nm);
  bool all_nan = true;
  for (long i = 0; i < nm; ++i) {
    for (long j = 0; j < nm; ++j) {
      m(i, j) = v[offset + i * nm + j];
      all_nan = all_nan && std::isnan(m(i, j));
    }
  }
  return all_nan ? Eigen::MatrixXd() : m;
}

}  // namespace

std::string ToString(DatabaseFormat format) {
  switch (format) {
    case DatabaseFormat::kFlapfarm:
      return "flapfarm";
    case DatabaseFormat::kCapytaine:
      return "capytaine";
    case DatabaseFormat::kBemio:
      return "bemio";
    case DatabaseFormat::kWamit:
      return "wamit";
    case DatabaseFormat::kNemoh:
      return "nemoh";
  }
  return "unknown";
}

bool FromString(const std::string& text, DatabaseFormat* format) {
  for (DatabaseFormat f :
       {DatabaseFormat::kFlapfarm, DatabaseFormat::kCapytaine, DatabaseFormat::kBemio,
        DatabaseFormat::kWamit, DatabaseFormat::kNemoh}) {
    if (ToString(f) == text) {
      *format = f;
      return true;
    }
  }
  return false;
}

// ---------------------------------------------------------------------------------------------
// flapfarm's own file.

void WriteFlapfarmNetcdf(const LayoutDatabase& db, const std::string& path) {
  ValidateLayoutDatabase(db, path);
  const HydroDatabase& first = db.geometries[0].hydro;
  const long nl = db.GeometryCount(), nw = first.omegas.size(), nh = first.headings.size(),
             nm = first.ModeCount(), nb = first.body_names.size();
  Nc f = Nc::Create(path, NC_NETCDF4);
  const int G = NC_GLOBAL;
  f.Text(G, "flapfarm_format", kFlapfarmFormat);
  f.Int(G, "format_version", kFormatVersion);
  f.Text(G, "source", db.metadata.source);
  f.Text(G, "source_file", db.metadata.source_file);
  f.Text(G, "flapfarm_version", db.metadata.flapfarm_version);
  f.Text(G, "written_by", WriterVersion());
  f.Text(G, "bem_options", db.metadata.bem_options);
  f.Text(G, "time_convention", db.metadata.time_convention);
  f.Text(G, "units", db.metadata.units);
  f.Text(G, "layout_parameter", db.layout_parameter);
  f.Text(
      G, "conventions",
      "added_mass[influenced_dof][radiating_dof]: force on influenced_dof per unit "
      "acceleration of radiating_dof; excitation per unit wave amplitude; complex last (re, im)");

  std::vector<std::string> messages, fingerprints;
  for (const GeometryData& g : db.geometries) {
    fingerprints.push_back(g.mesh_fingerprint);
    for (size_t w = 0; w < g.hydro.summaries.size(); ++w)
      messages.push_back(g.hydro.summaries[w].message);
  }
  const bool has_summaries = messages.size() == static_cast<size_t>(nl * nw);
  bool has_haskind = true;
  for (const GeometryData& g : db.geometries) {
    for (long w = 0; w < nw; ++w) {
      has_haskind = has_haskind && w < static_cast<long>(g.hydro.haskind.size()) &&
                    g.hydro.haskind[w].rows() == nm && g.hydro.haskind[w].cols() == nh;
    }
  }
  const int dl = f.Dim("layout", nl), dw = f.Dim("omega", nw), dh = f.Dim("wave_direction", nh),
            di = f.Dim("influenced_dof", nm), dj = f.Dim("radiating_dof", nm),
            db_ = f.Dim("body", nb), dc = f.Dim("complex", 2);
  std::vector<std::string> all_names = first.mode_names;
  all_names.insert(all_names.end(), first.body_names.begin(), first.body_names.end());
  const size_t name_len = MaxLength(all_names), fp_len = MaxLength(fingerprints),
               msg_len = MaxLength(messages);
  const int dn = f.Dim("name_length", name_len), dfp = f.Dim("fingerprint_length", fp_len),
            dmsg = f.Dim("message_length", msg_len);
  const int v_layout = f.Var("layout_value", NC_DOUBLE, {dl});
  f.Text(v_layout, "long_name", db.layout_parameter);
  const int v_omega = f.Var("omega", NC_DOUBLE, {dw});
  f.Text(v_omega, "units", "rad/s");
  const int v_dir = f.Var("wave_direction", NC_DOUBLE, {dh});
  f.Text(v_dir, "units", "rad");
  const int v_mode = f.Var("mode_name", NC_CHAR, {di, dn});
  const int v_mode_body = f.Var("mode_body", NC_INT, {di});
  const int v_body = f.Var("body_name", NC_CHAR, {db_, dn});
  const int v_complex = f.Var("complex", NC_CHAR, {dc, f.Dim("string2", 2)});
  const int v_rho = f.Var("rho", NC_DOUBLE, {}), v_g = f.Var("g", NC_DOUBLE, {}),
            v_depth = f.Var("water_depth", NC_DOUBLE, {});
  f.Text(v_depth, "units", "m (inf: deep water)");
  const int v_fp = f.Var("mesh_fingerprint", NC_CHAR, {dl, dfp});
  // Without _Encoding xarray leaves char arrays as bytes (b're'), so .sel(complex="re") fails.
  for (int v : {v_mode, v_body, v_complex, v_fp}) f.Text(v, "_Encoding", "utf-8");
  const int v_a = f.Var("added_mass", NC_DOUBLE, {dl, dw, di, dj});
  const int v_b = f.Var("radiation_damping", NC_DOUBLE, {dl, dw, di, dj});
  const char* parts[4] = {"excitation_force", "Froude_Krylov_force", "diffraction_force",
                          "haskind_force"};
  int v_x[4];
  for (int p = 0; p < (has_haskind ? 4 : 3); ++p)
    v_x[p] = f.Var(parts[p], NC_DOUBLE, {dl, dw, dh, di, dc});
  const int v_c = f.Var("hydrostatic_stiffness", NC_DOUBLE, {dl, di, dj});
  const int v_a0 = f.Var("added_mass_zero_frequency", NC_DOUBLE, {dl, di, dj});
  const int v_ainf = f.Var("added_mass_infinite_frequency", NC_DOUBLE, {dl, di, dj});
  const int v_mass = f.Var("inertia_matrix", NC_DOUBLE, {dl, di, dj});
  for (int v : {v_a0, v_ainf, v_mass}) f.Text(v, "comment", "all NaN: unknown");
  int v_term = -1, v_wall = -1, v_asm = -1, v_solve = -1, v_panels = -1, v_rcond = -1, v_msg = -1;
  if (has_summaries) {
    v_term = f.Var("bem_termination", NC_INT, {dl, dw});
    f.Text(v_term, "comment", "0 not_run, 1 success, 2 singular_matrix, 3 non_finite");
    v_wall = f.Var("bem_wall_time_s", NC_DOUBLE, {dl, dw});
    v_asm = f.Var("bem_assembly_time_s", NC_DOUBLE, {dl, dw});
    v_solve = f.Var("bem_solve_time_s", NC_DOUBLE, {dl, dw});
    v_panels = f.Var("bem_panel_count", NC_INT, {dl, dw});
    v_rcond = f.Var("bem_reciprocal_condition", NC_DOUBLE, {dl, dw});
    v_msg = f.Var("bem_message", NC_CHAR, {dl, dw, dmsg});
    f.Text(v_msg, "_Encoding", "utf-8");
  }
  f.Put(v_layout, db.layout_values);
  f.Put(v_omega, first.omegas);
  f.Put(v_dir, first.headings);
  f.PutStrings(v_mode, first.mode_names, name_len);
  f.PutInts(v_mode_body, first.mode_bodies);
  f.PutStrings(v_body, first.body_names, name_len);
  f.PutStrings(v_complex, {"re", "im"}, 2);
  f.Put(v_rho, {first.environment.rho_kg_m3});
  f.Put(v_g, {first.environment.g_m_s2});
  f.Put(v_depth, {first.environment.depth_m});
  f.PutStrings(v_fp, fingerprints, fp_len);
  std::vector<double> a, b, c, a0, ainf, mass, x[4], wall, asmb, solve, rcond;
  std::vector<int> term, panels;
  for (const GeometryData& g : db.geometries) {
    const HydroDatabase& h = g.hydro;
    for (long w = 0; w < nw; ++w) {
      AppendMatrix(h.added_mass[w], nm, &a);
      AppendMatrix(h.damping[w], nm, &b);
      const Eigen::MatrixXcd* src[4] = {&h.excitation[w], &h.froude_krylov[w], &h.diffraction[w],
                                        has_haskind ? &h.haskind[w] : nullptr};
      for (int p = 0; p < (has_haskind ? 4 : 3); ++p) {
        for (long k = 0; k < nh; ++k) {
          for (long i = 0; i < nm; ++i) {
            x[p].push_back((*src[p])(i, k).real());
            x[p].push_back((*src[p])(i, k).imag());
          }
        }
      }
      if (has_summaries) {
        const BemSummary& s = h.summaries[w];
        term.push_back(static_cast<int>(s.termination));
        wall.push_back(s.wall_time_s);
        asmb.push_back(s.assembly_time_s);
        solve.push_back(s.solve_time_s);
        panels.push_back(s.panel_count);
        rcond.push_back(s.reciprocal_condition);
      }
    }
    AppendMatrix(h.restoring, nm, &c);
    AppendMatrix(g.added_mass_zero, nm, &a0);
    AppendMatrix(g.added_mass_infinite, nm, &ainf);
    AppendMatrix(g.inertia, nm, &mass);
  }
  f.Put(v_a, a);
  f.Put(v_b, b);
  for (int p = 0; p < (has_haskind ? 4 : 3); ++p) f.Put(v_x[p], x[p]);
  f.Put(v_c, c);
  f.Put(v_a0, a0);
  f.Put(v_ainf, ainf);
  f.Put(v_mass, mass);
  if (has_summaries) {
    f.PutInts(v_term, term);
    f.Put(v_wall, wall);
    f.Put(v_asm, asmb);
    f.Put(v_solve, solve);
    f.PutInts(v_panels, panels);
    f.Put(v_rcond, rcond);
    f.PutStrings(v_msg, messages, msg_len);
  }
  f.Close();
}

LayoutDatabase ReadFlapfarmNetcdf(const std::string& path) {
  Nc f = Nc::Open(path);
  const int G = NC_GLOBAL;
  if (!f.HasAtt(G, "flapfarm_format") || f.GetText(G, "flapfarm_format") != kFlapfarmFormat) {
    throw InputError(path, 0, "flapfarm_format", "not a flapfarm hydrodynamic database");
  }
  const int version = f.GetInt(G, "format_version");
  if (version != kFormatVersion) {
    throw InputError(path, 0, "format_version",
                     "format version " + std::to_string(version) + ", this build reads " +
                         std::to_string(kFormatVersion));
  }
  LayoutDatabase db;
  db.metadata.source = f.GetText(G, "source");
  db.metadata.source_file = f.GetText(G, "source_file");
  db.metadata.flapfarm_version = f.GetText(G, "flapfarm_version");
  db.metadata.bem_options = f.GetText(G, "bem_options");
  db.metadata.time_convention = f.GetText(G, "time_convention");
  db.metadata.units = f.GetText(G, "units");
  db.layout_parameter = f.GetText(G, "layout_parameter");
  db.layout_values = f.Get("layout_value");
  const size_t nl = db.layout_values.size();
  HydroDatabase base;
  base.omegas = f.Get("omega");
  base.headings = f.Get("wave_direction");
  base.mode_names = f.GetStrings("mode_name");
  base.mode_bodies = f.GetInts("mode_body");
  base.body_names = f.GetStrings("body_name");
  base.environment.rho_kg_m3 = f.GetScalar("rho");
  base.environment.g_m_s2 = f.GetScalar("g");
  base.environment.depth_m = f.GetScalar("water_depth");
  const long nw = base.omegas.size(), nh = base.headings.size(), nm = base.ModeCount();
  const std::vector<std::string> fps = f.GetStrings("mesh_fingerprint");
  const std::vector<double> a = f.Get("added_mass"), b = f.Get("radiation_damping"),
                            c = f.Get("hydrostatic_stiffness"),
                            a0 = f.Get("added_mass_zero_frequency"),
                            ainf = f.Get("added_mass_infinite_frequency"),
                            mass = f.Get("inertia_matrix");
  const bool has_haskind = f.HasVar("haskind_force");
  const char* parts[4] = {"excitation_force", "Froude_Krylov_force", "diffraction_force",
                          "haskind_force"};
  std::vector<double> x[4];
  for (int p = 0; p < (has_haskind ? 4 : 3); ++p) x[p] = f.Get(parts[p]);
  const bool has_summaries = f.HasVar("bem_termination");
  std::vector<int> term, panels;
  std::vector<double> wall, asmb, solve, rcond;
  std::vector<std::string> msgs;
  if (has_summaries) {
    term = f.GetInts("bem_termination");
    panels = f.GetInts("bem_panel_count");
    wall = f.Get("bem_wall_time_s");
    asmb = f.Get("bem_assembly_time_s");
    solve = f.Get("bem_solve_time_s");
    rcond = f.Get("bem_reciprocal_condition");
    msgs = f.GetStrings("bem_message");
  }
  if (a.size() != nl * nw * nm * nm || x[0].size() != nl * nw * nh * nm * 2) {
    throw InputError(path, 0, "added_mass", "variable sizes do not match the axes");
  }
  for (size_t l = 0; l < nl; ++l) {
    GeometryData g;
    g.hydro = base;
    g.mesh_fingerprint = l < fps.size() ? fps[l] : "";
    for (long w = 0; w < nw; ++w) {
      const size_t lw = l * nw + w;
      Eigen::MatrixXd am = MatrixOrEmpty(a, lw * nm * nm, nm),
                      bm = MatrixOrEmpty(b, lw * nm * nm, nm);
      if (am.size() == 0) am = Eigen::MatrixXd::Constant(nm, nm, kNaN);
      if (bm.size() == 0) bm = Eigen::MatrixXd::Constant(nm, nm, kNaN);
      g.hydro.added_mass.push_back(am);
      g.hydro.damping.push_back(bm);
      std::vector<Eigen::MatrixXcd>* dst[4] = {&g.hydro.excitation, &g.hydro.froude_krylov,
                                               &g.hydro.diffraction, &g.hydro.haskind};
      for (int p = 0; p < 4; ++p) {
        if (p == 3 && !has_haskind) {
          g.hydro.haskind.push_back(Eigen::MatrixXcd());
          continue;
        }
        Eigen::MatrixXcd m(nm, nh);
        for (long k = 0; k < nh; ++k) {
          for (long i = 0; i < nm; ++i) {
            const size_t o = ((lw * nh + k) * nm + i) * 2;
            m(i, k) = {x[p][o], x[p][o + 1]};
          }
        }
        dst[p]->push_back(m);
      }
      BemSummary s;
      if (has_summaries) {
        s.termination = static_cast<Termination>(term[lw]);
        s.wall_time_s = wall[lw];
        s.assembly_time_s = asmb[lw];
        s.solve_time_s = solve[lw];
        s.panel_count = panels[lw];
        s.reciprocal_condition = rcond[lw];
        s.message = msgs[lw];
      } else {
        s.termination = Termination::kSuccess;
        s.message = "read from file";
      }
      g.hydro.summaries.push_back(s);
    }
    g.hydro.restoring = MatrixOrEmpty(c, l * nm * nm, nm);
    if (g.hydro.restoring.size() == 0) g.hydro.restoring = Eigen::MatrixXd::Zero(nm, nm);
    g.added_mass_zero = MatrixOrEmpty(a0, l * nm * nm, nm);
    g.added_mass_infinite = MatrixOrEmpty(ainf, l * nm * nm, nm);
    g.inertia = MatrixOrEmpty(mass, l * nm * nm, nm);
    db.geometries.push_back(std::move(g));
  }
  ValidateLayoutDatabase(db, path);
  return db;
}

// ---------------------------------------------------------------------------------------------
// Capytaine.

void WriteCapytaineNetcdf(const LayoutDatabase& db, int geometry, const std::string& path) {
  ValidateLayoutDatabase(db, path);
  const GeometryData& geo = OneGeometry(db, geometry, path);
  const HydroDatabase& h = geo.hydro;
  const long nw = h.omegas.size(), nh = h.headings.size(), nm = h.ModeCount();
  const Environment& env = h.environment;
  Nc f = Nc::Create(path, NC_64BIT_OFFSET);  // as Capytaine's own files
  std::vector<std::string> dofs;
  for (const std::string& n : h.mode_names) dofs.push_back(ToCapytaineDof(n));
  std::string body_name;
  for (const std::string& b : h.body_names) body_name += (body_name.empty() ? "" : "+") + b;
  const size_t dof_len = MaxLength(dofs), body_len = MaxLength({body_name});
  const int dw = f.Dim("omega", nw), dr = f.Dim("radiating_dof", nm),
            di = f.Dim("influenced_dof", nm), dh = f.Dim("wave_direction", nh),
            dc = f.Dim("complex", 2);
  const int ds = f.Dim("string" + std::to_string(dof_len), dof_len);
  const int dbn = body_len == dof_len ? ds : f.Dim("string" + std::to_string(body_len), body_len);
  const int ds2 = dof_len == 2 ? ds : f.Dim("string2", 2);
  const int G = NC_GLOBAL;
  f.Text(G, "capytaine_version", "compatible (written by flapfarm)");
  f.Text(G, "flapfarm_version", WriterVersion());
  f.Text(G, "source", db.metadata.source);
  f.Text(G, "mesh_fingerprint", geo.mesh_fingerprint);
  f.Text(G, "bem_options", db.metadata.bem_options);
  f.Text(G, "time_convention", "exp(-i omega t) (Capytaine's)");
  const std::string coords =
      "body_name forward_speed freq g period rho water_depth wavelength wavenumber";
  const int v_a = f.Var("added_mass", NC_DOUBLE, {dw, dr, di});
  f.Text(v_a, "long_name", "Added mass");
  f.Text(v_a, "coordinates", coords);
  const int v_b = f.Var("radiation_damping", NC_DOUBLE, {dw, dr, di});
  f.Text(v_b, "long_name", "Radiation damping");
  f.Text(v_b, "coordinates", coords);
  const char* axis_names[5] = {"omega", "freq", "period", "wavenumber", "wavelength"};
  const char* axis_long[5] = {"Angular frequency", "Frequency", "Period", "Angular wavenumber",
                              "Wave length"};
  const char* axis_units[5] = {"rad/s", "Hz", "s", "rad/m", "m"};
  int v_axis[5];
  for (int k = 0; k < 5; ++k) {
    v_axis[k] = f.Var(axis_names[k], NC_DOUBLE, {dw});
    f.Text(v_axis[k], "long_name", axis_long[k]);
    f.Text(v_axis[k], "units", axis_units[k]);
  }
  const int v_body = f.Var("body_name", NC_CHAR, {dbn});
  const int v_rdof = f.Var("radiating_dof", NC_CHAR, {dr, ds});
  f.Text(v_rdof, "long_name", "Radiating DOF");
  const int v_idof = f.Var("influenced_dof", NC_CHAR, {di, ds});
  f.Text(v_idof, "long_name", "Influenced DOF");
  const int v_mass = f.Var("inertia_matrix", NC_DOUBLE, {di, dr});
  const int v_khs = f.Var("hydrostatic_stiffness", NC_DOUBLE, {di, dr});
  const int v_dir = f.Var("wave_direction", NC_DOUBLE, {dh});
  f.Text(v_dir, "long_name", "Wave direction");
  f.Text(v_dir, "units", "rad");
  const char* parts[3] = {"diffraction_force", "Froude_Krylov_force", "excitation_force"};
  int v_x[3];
  for (int p = 0; p < 3; ++p) {
    v_x[p] = f.Var(parts[p], NC_DOUBLE, {dc, dw, dh, di});
    f.Text(v_x[p], "coordinates", coords);
  }
  const int v_complex = f.Var("complex", NC_CHAR, {dc, ds2});
  // xarray decodes a char array to str only with _Encoding (as Capytaine's files carry it), so
  // ds.sel(complex="re") and Capytaine's own merge of complex values work on this file.
  for (int v : {v_body, v_rdof, v_idof, v_complex}) f.Text(v, "_Encoding", "utf-8");
  const int v_g = f.Var("g", NC_DOUBLE, {}), v_rho = f.Var("rho", NC_DOUBLE, {}),
            v_depth = f.Var("water_depth", NC_DOUBLE, {}),
            v_speed = f.Var("forward_speed", NC_DOUBLE, {});
  for (int v : {v_mass, v_khs})
    f.Text(v, "coordinates", "body_name forward_speed g rho water_depth");
  for (int v :
       {v_a, v_b, v_mass, v_khs, v_dir, v_x[0], v_x[1], v_x[2], v_g, v_rho, v_depth, v_speed}) {
    f.FillNaN(v);
  }
  for (int v : v_axis) f.FillNaN(v);
  f.Check(nc_enddef(f.id()), "end definitions");
  std::vector<double> a, b, axes[5];
  for (long w = 0; w < nw; ++w) {
    const double omega = h.omegas[w], k = WaveNumber(omega, env.depth_m, env.g_m_s2);
    axes[0].push_back(omega);
    axes[1].push_back(omega / (2.0 * M_PI));
    axes[2].push_back(2.0 * M_PI / omega);
    axes[3].push_back(k);
    axes[4].push_back(2.0 * M_PI / k);
    for (long j = 0; j < nm; ++j) {  // radiating
      for (long i = 0; i < nm; ++i) {
        a.push_back(h.added_mass[w](i, j));
        b.push_back(h.damping[w](i, j));
      }
    }
  }
  f.Put(v_a, a);
  f.Put(v_b, b);
  for (int k = 0; k < 5; ++k) f.Put(v_axis[k], axes[k]);
  f.PutStrings(v_body, {body_name}, body_len);
  f.PutStrings(v_rdof, dofs, dof_len);
  f.PutStrings(v_idof, dofs, dof_len);
  std::vector<double> mass, khs;
  for (long i = 0; i < nm; ++i) {
    for (long j = 0; j < nm; ++j) {
      mass.push_back(geo.inertia.size() ? geo.inertia(i, j) : kNaN);
      khs.push_back(h.restoring(i, j));
    }
  }
  f.Put(v_mass, mass);
  f.Put(v_khs, khs);
  f.Put(v_dir, h.headings);
  const std::vector<Eigen::MatrixXcd>* src[3] = {&h.diffraction, &h.froude_krylov, &h.excitation};
  for (int p = 0; p < 3; ++p) {
    std::vector<double> x;
    for (int part = 0; part < 2; ++part) {
      for (long w = 0; w < nw; ++w) {
        for (long k = 0; k < nh; ++k) {
          for (long i = 0; i < nm; ++i) {
            const std::complex<double> z = std::conj((*src[p])[w](i, k));  // exp(-i omega t)
            x.push_back(part == 0 ? z.real() : z.imag());
          }
        }
      }
    }
    f.Put(v_x[p], x);
  }
  f.PutStrings(v_complex, {"re", "im"}, 2);
  f.Put(v_g, {env.g_m_s2});
  f.Put(v_rho, {env.rho_kg_m3});
  f.Put(v_depth, {env.depth_m});
  f.Put(v_speed, {0.0});
  f.Close();
}

LayoutDatabase ReadCapytaineNetcdf(const std::string& path) {
  Nc f = Nc::Open(path);
  for (const char* v : {"added_mass", "radiation_damping", "omega", "radiating_dof",
                        "influenced_dof", "wave_direction", "excitation_force"}) {
    if (!f.HasVar(v)) throw InputError(path, 0, v, std::string("not a Capytaine dataset: no ") + v);
  }
  if (f.HasVar("forward_speed") && f.GetScalar("forward_speed") != 0.0) {
    throw InputError(path, 0, "forward_speed", "forward speed is not supported");
  }
  const std::vector<double> omega_all = f.Get("omega");
  const std::vector<std::string> rdof = f.GetStrings("radiating_dof"),
                                 idof = f.GetStrings("influenced_dof");
  if (rdof != idof) {
    throw InputError(path, 0, "radiating_dof", "radiating and influenced dofs differ");
  }
  LayoutDatabase db;
  db.metadata.source = "capytaine";
  db.metadata.source_file = path;
  if (f.HasAtt(NC_GLOBAL, "capytaine_version")) {
    db.metadata.source += " " + f.GetText(NC_GLOBAL, "capytaine_version");
  }
  db.MakeSingleGeometry();
  GeometryData& geo = db.geometries[0];
  if (f.HasAtt(NC_GLOBAL, "mesh_fingerprint")) {
    geo.mesh_fingerprint = f.GetText(NC_GLOBAL, "mesh_fingerprint");
  }
  HydroDatabase& h = geo.hydro;
  h.environment.rho_kg_m3 = f.GetScalar("rho");
  h.environment.g_m_s2 = f.GetScalar("g");
  h.environment.depth_m = f.GetScalar("water_depth");
  for (const std::string& d : rdof) {
    const std::string name = FromCapytaineDof(d);
    const size_t sep = name.rfind("__");
    const std::string body = sep == std::string::npos ? "body" : name.substr(0, sep);
    auto it = std::find(h.body_names.begin(), h.body_names.end(), body);
    if (it == h.body_names.end()) {
      h.body_names.push_back(body);
      it = h.body_names.end() - 1;
    }
    h.mode_names.push_back(name);
    h.mode_bodies.push_back(static_cast<int>(it - h.body_names.begin()));
  }
  h.headings = f.Get("wave_direction");
  const long nm = h.ModeCount(), nh = h.headings.size();
  const Array a(f, "added_mass", {"omega", "radiating_dof", "influenced_dof"});
  const Array b(f, "radiation_damping", {"omega", "radiating_dof", "influenced_dof"});
  const std::vector<std::string> xorder = {"complex", "omega", "wave_direction", "influenced_dof"};
  const Array ex(f, "excitation_force", xorder);
  const bool parts = f.HasVar("Froude_Krylov_force") && f.HasVar("diffraction_force");
  std::unique_ptr<Array> fk, df;
  if (parts) {
    fk = std::make_unique<Array>(f, "Froude_Krylov_force", xorder);
    df = std::make_unique<Array>(f, "diffraction_force", xorder);
  }
  int dropped = 0;
  for (size_t w = 0; w < omega_all.size(); ++w) {
    Eigen::MatrixXd am(nm, nm), bm(nm, nm);
    for (long i = 0; i < nm; ++i) {
      for (long j = 0; j < nm; ++j) {
        am(i, j) = a({w, static_cast<size_t>(j), static_cast<size_t>(i)});
        bm(i, j) = b({w, static_cast<size_t>(j), static_cast<size_t>(i)});
      }
    }
    if (omega_all[w] == 0.0) {
      geo.added_mass_zero = am;
      continue;
    }
    if (std::isinf(omega_all[w])) {
      geo.added_mass_infinite = am;
      continue;
    }
    auto complex_of = [&](const Array& x) {
      Eigen::MatrixXcd m(nm, nh);
      for (long k = 0; k < nh; ++k) {
        for (long i = 0; i < nm; ++i) {
          const size_t kk = k, ii = i;
          m(i, k) = std::conj(std::complex<double>(x({0, w, kk, ii}), x({1, w, kk, ii})));
        }
      }
      return m;
    };
    const Eigen::MatrixXcd xm = complex_of(ex);
    if (!am.allFinite() || !bm.allFinite() || !xm.allFinite()) {
      ++dropped;  // Capytaine writes NaN where a problem was not solved
      continue;
    }
    h.omegas.push_back(omega_all[w]);
    h.added_mass.push_back(am);
    h.damping.push_back(bm);
    h.excitation.push_back(xm);
    h.froude_krylov.push_back(parts ? complex_of(*fk) : Eigen::MatrixXcd::Zero(nm, nh));
    h.diffraction.push_back(parts ? complex_of(*df) : h.excitation.back());
    h.haskind.push_back(Eigen::MatrixXcd());
    BemSummary s;
    s.termination = Termination::kSuccess;
    s.message = "read from file";
    h.summaries.push_back(s);
  }
  if (dropped > 0) {
    db.metadata.source += "; " + std::to_string(dropped) + " frequencies with NaN left out";
  }
  h.restoring = Eigen::MatrixXd::Zero(nm, nm);
  if (f.HasVar("hydrostatic_stiffness")) {
    const Array c(f, "hydrostatic_stiffness", {"influenced_dof", "radiating_dof"});
    for (long i = 0; i < nm; ++i) {
      for (long j = 0; j < nm; ++j) h.restoring(i, j) = c({size_t(i), size_t(j)});
    }
  }
  if (f.HasVar("inertia_matrix")) {
    const Array m(f, "inertia_matrix", {"influenced_dof", "radiating_dof"});
    Eigen::MatrixXd mm(nm, nm);
    bool all_nan = true;
    for (long i = 0; i < nm; ++i) {
      for (long j = 0; j < nm; ++j) {
        mm(i, j) = m({size_t(i), size_t(j)});
        all_nan = all_nan && std::isnan(mm(i, j));
      }
    }
    if (!all_nan) geo.inertia = mm;
  }
  ValidateLayoutDatabase(db, path);
  return db;
}

// ---------------------------------------------------------------------------------------------
// BEMIO-style HDF5 (WEC-Sim's writeBEMIOH5.m layout; netCDF-4 writes HDF5).

namespace {

// Writes values with HDF5 (C order) shape `shape`, dims named in the root group.
class BemioWriter {
 public:
  explicit BemioWriter(Nc* f) : f_(f) {}
  void Write(const std::string& path, const std::vector<size_t>& shape,
             const std::vector<double>& values, const std::string& description,
             const std::string& units) {
    const size_t slash = path.rfind('/');
    const Nc g = f_->Group(path.substr(1, slash - 1), true);
    std::vector<int> dims;
    for (size_t n : shape) dims.push_back(DimOf(n));
    const int v = g.Var(path.substr(slash + 1), NC_DOUBLE, dims);
    g.Text(v, "description", description);
    g.Text(v, "units", units);
    g.Put(v, values);
  }
  void WriteString(const std::string& path, const std::string& value) {
    const size_t slash = path.rfind('/');
    const Nc g = f_->Group(path.substr(1, slash - 1), true);
    const int v = g.Var(path.substr(slash + 1), NC_STRING, {});
    const char* p = value.c_str();
    g.Check(nc_put_var_string(g.id(), v, &p), "write " + path);
  }

 private:
  int DimOf(size_t n) {
    auto it = dims_.find(n);
    if (it != dims_.end()) return it->second;
    const int d = f_->Dim("dim_" + std::to_string(n), n);
    dims_[n] = d;
    return d;
  }
  Nc* f_;
  std::map<size_t, int> dims_;
};

// BEMIO's radiation_damping/state_space group of one body (rows: its modes), kernels padded to
// the largest order with zeros, normalised by rho as BEMIO's K.
void WriteStateSpace(const RadiationStateSpace& ss, const std::vector<size_t>& rows, size_t nm,
                     double rho, const std::vector<double>& t, const std::string& body,
                     BemioWriter* out) {
  const size_t m = rows.size(), o = std::max(ss.max_order, 1), nt = t.size();
  std::vector<double> a, b, c, d, k, order, r2, conv;
  for (size_t i : rows) {
    for (size_t j = 0; j < nm; ++j) {
      const KernelStateSpace& s = ss.kernels[i * nm + j];
      for (size_t r = 0; r < o; ++r) {
        for (size_t q = 0; q < o; ++q) {
          a.push_back(int(r) < s.order && int(q) < s.order ? s.a(r, q) : 0.0);
        }
        b.push_back(int(r) < s.order ? s.b(r, 0) : 0.0);
        c.push_back(int(r) < s.order ? s.c(0, r) / rho : 0.0);
      }
      d.push_back(s.d / rho);
      for (double v : StateSpaceImpulseResponse(s, t)) k.push_back(v / rho);
      order.push_back(s.order);
      r2.push_back(s.r2);
      conv.push_back(s.converged ? 1.0 : 0.0);
    }
  }
  const std::string g = body + "/hydro_coeffs/radiation_damping/state_space/";
  out->Write(g + "A/all", {m, nm, o, o}, a, "State Space A Coefficient", "");
  out->Write(g + "B/all", {m, nm, o, 1}, b, "State Space B Coefficient", "");
  out->Write(g + "C/all", {m, nm, 1, o}, c, "State Space C Coefficient", "");
  out->Write(g + "D/all", {m, nm}, d, "State Space D Coefficient", "");
  out->Write(g + "K/all", {m, nm, nt}, k, "State Space K Coefficient", "");
  out->Write(g + "it", {m, nm}, order, "Order of state space realization", "");
  out->Write(g + "r2t", {m, nm}, r2, "State space curve fitting R**2 value", "");
  out->Write(g + "conv", {m, nm}, conv, "State space conversion status", "");
}

}  // namespace

void WriteBemioH5(const LayoutDatabase& db, int geometry, const std::string& path,
                  const BemioExtras& extras) {
  ValidateLayoutDatabase(db, path);
  const GeometryData& geo = OneGeometry(db, geometry, path);
  const HydroDatabase& h = geo.hydro;
  const Environment& env = h.environment;
  const double rho = env.rho_kg_m3, g = env.g_m_s2;
  const size_t nw = h.omegas.size(), nh = h.headings.size(), nm = h.ModeCount();
  Nc f = Nc::Create(path, NC_NETCDF4);
  BemioWriter out(&f);
  out.WriteString("/bem_data/code", "flapfarm " + WriterVersion());
  out.Write("/simulation_parameters/scaled", {1, 1}, {0.0}, "", "");
  out.Write("/simulation_parameters/g", {1, 1}, {g}, "Gravitational acceleration", "m/s^2");
  out.Write("/simulation_parameters/rho", {1, 1}, {rho}, "Water density", "kg/m^3");
  std::vector<double> periods, deg;
  for (double w : h.omegas) periods.push_back(2.0 * M_PI / w);
  for (double b : h.headings) deg.push_back(b * 180.0 / M_PI);
  out.Write("/simulation_parameters/T", {nw, 1}, periods, "Wave periods", "s");
  out.Write("/simulation_parameters/w", {nw, 1}, h.omegas, "Wave frequencies", "rad/s");
  if (env.IsDeep()) {
    out.WriteString("/simulation_parameters/water_depth", "infinite");
  } else {
    out.Write("/simulation_parameters/water_depth", {1, 1}, {env.depth_m}, "Water depth", "m");
  }
  out.Write("/simulation_parameters/wave_dir", {nh, 1}, deg, "Wave direction", "deg");
  std::string names;
  for (const std::string& n : h.mode_names) names += (names.empty() ? "" : "\n") + n;
  out.WriteString("/flapfarm/mode_names", names);
  out.WriteString("/flapfarm/source", db.metadata.source);
  out.WriteString("/flapfarm/mesh_fingerprint", geo.mesh_fingerprint);
  // Impulse responses as BEMIO computes them; the infinite-frequency added mass from the database
  // when it holds one, else Ogilvie's estimate from the radiation IRF (impulse_response.h).
  const RadiationImpulseResponse rad = ComputeRadiationImpulseResponse(h, extras.irf);
  const ExcitationImpulseResponse exc = ComputeExcitationImpulseResponse(h, extras.irf);
  const bool ainf_given = geo.added_mass_infinite.size() > 0;
  const Eigen::MatrixXd& added_mass_infinite =
      ainf_given ? geo.added_mass_infinite : rad.added_mass_infinite;
  out.WriteString("/flapfarm/added_mass_infinite_source",
                  ainf_given ? "database"
                             : "Ogilvie's relation from the radiation IRF, mean over the "
                               "database frequencies (BEMIO's radiationIRF)");
  if (!ainf_given) {
    // How far the per-frequency Ogilvie estimates spread: a band that stops short of A's
    // high-frequency limit shows here first.
    std::vector<double> spread;
    for (size_t i = 0; i < nm; ++i) {
      for (size_t j = 0; j < nm; ++j) spread.push_back(rad.added_mass_infinite_spread(i, j));
    }
    out.Write("/flapfarm/added_mass_infinite_spread", {nm, nm}, spread,
              "max - min of the per-frequency Ogilvie estimates of A_inf (not normalized)", "SI");
  }
  const RadiationStateSpace* ss = extras.state_space;
  if (ss != nullptr && ss->kernels.size() != nm * nm) {
    throw InputError(path, 0, "state_space",
                     "state-space fit has " + std::to_string(ss->kernels.size()) +
                         " kernels, expected " + std::to_string(nm * nm));
  }
  if (ss != nullptr) out.WriteString("/flapfarm/state_space_method", ss->method);
  const size_t nt = rad.t.size(), nte = exc.t.size();
  size_t start = 0;
  for (size_t body = 0; body < h.body_names.size(); ++body) {
    std::vector<size_t> rows;
    for (size_t i = 0; i < nm; ++i) {
      if (h.mode_bodies[i] == static_cast<int>(body)) rows.push_back(i);
    }
    for (size_t k = 0; k < rows.size(); ++k) {
      if (rows[k] != start + k) {
        throw InputError(path, 0, "modes", "BEMIO needs each body's modes contiguous");
      }
    }
    const size_t m = rows.size();
    const std::string b = "/body" + std::to_string(body + 1);
    out.WriteString(b + "/properties/name", h.body_names[body]);
    out.Write(b + "/properties/body_number", {1, 1}, {double(body + 1)},
              "Number of rigid body from the BEM simulation", "");
    BemioBodyProperties props;  // zeros when the caller knows no mass properties
    if (body < extras.bodies.size()) props = extras.bodies[body];
    const Eigen::Vector3d& cb = props.centre_of_buoyancy_m;
    const Eigen::Vector3d& cg = props.centre_of_gravity_m;
    out.Write(b + "/properties/cb", {3, 1}, {cb.x(), cb.y(), cb.z()}, "Center of buoyancy", "m");
    out.Write(b + "/properties/cg", {3, 1}, {cg.x(), cg.y(), cg.z()}, "Center of gravity", "m");
    out.Write(b + "/properties/disp_vol", {1, 1}, {props.displaced_volume_m3}, "Displaced volume",
              "m^3");
    out.Write(b + "/properties/dof", {1, 1}, {double(m)}, "Degrees of freedom", "");
    out.Write(b + "/properties/dof_start", {1, 1}, {double(start + 1)}, "Degrees of freedom", "");
    out.Write(b + "/properties/dof_end", {1, 1}, {double(start + m)}, "Degrees of freedom", "");
    std::vector<double> khs, a, bb, ainf;
    for (size_t i : rows) {
      for (size_t j : rows) khs.push_back(h.restoring(i, j) / (rho * g));
    }
    out.Write(b + "/hydro_coeffs/linear_restoring_stiffness", {m, m}, khs,
              "Hydrostatic stiffness matrix (normalized by rho*g)", "N/m");
    for (size_t i : rows) {
      for (size_t j = 0; j < nm; ++j) {
        for (size_t w = 0; w < nw; ++w) {
          a.push_back(h.added_mass[w](i, j) / rho);
          bb.push_back(h.damping[w](i, j) / (rho * h.omegas[w]));
        }
        ainf.push_back(added_mass_infinite(i, j) / rho);
      }
    }
    out.Write(b + "/hydro_coeffs/added_mass/all", {m, nm, nw}, a, "Added mass (normalized by rho)",
              "kg");
    out.Write(b + "/hydro_coeffs/added_mass/inf_freq", {m, nm}, ainf,
              "Infinite frequency added mass (normalized by rho)", "kg");
    out.Write(b + "/hydro_coeffs/radiation_damping/all", {m, nm, nw}, bb,
              "Radiation damping (normalized by rho*w)", "N-s/m");
    const std::pair<std::string, const std::vector<Eigen::MatrixXcd>*> parts[3] = {
        {"/hydro_coeffs/excitation/", &h.excitation},
        {"/hydro_coeffs/excitation/froude-krylov/", &h.froude_krylov},
        {"/hydro_coeffs/excitation/scattering/", &h.diffraction}};
    for (const auto& [prefix, src] : parts) {
      std::vector<double> re, im, mag, ph;
      for (size_t i : rows) {
        for (size_t k = 0; k < nh; ++k) {
          for (size_t w = 0; w < nw; ++w) {
            const std::complex<double> z = (*src)[w](i, k) / (rho * g);
            re.push_back(z.real());
            im.push_back(z.imag());
            mag.push_back(std::abs(z));
            ph.push_back(std::arg(z));
          }
        }
      }
      const std::vector<size_t> shape = {m, nh, nw};
      out.Write(b + prefix + "re", shape, re, "Real component (normalized by rho*g)", "N");
      out.Write(b + prefix + "im", shape, im, "Imaginary component (normalized by rho*g)", "N");
      out.Write(b + prefix + "mag", shape, mag, "Magnitude (normalized by rho*g)", "N");
      out.Write(b + prefix + "phase", shape, ph, "Phase angle", "rad");
    }
    std::vector<double> kr, ke;
    for (size_t i : rows) {
      for (size_t j = 0; j < nm; ++j) {
        for (size_t n = 0; n < nt; ++n) kr.push_back(rad.kernel[n](i, j) / rho);
      }
      for (size_t k = 0; k < nh; ++k) {
        for (size_t n = 0; n < nte; ++n) ke.push_back(exc.kernel[n](i, k) / (rho * g));
      }
    }
    const std::string rirf = b + "/hydro_coeffs/radiation_damping/impulse_response_fun/";
    out.Write(rirf + "K", {m, nm, nt}, kr, "Impulse response function", "");
    out.Write(rirf + "t", {nt, 1}, rad.t, "Time vector for the impulse response function", "s");
    out.Write(rirf + "w", {rad.w.size(), 1}, rad.w,
              "Interpolated frequencies used to compute the impulse response function", "rad/s");
    const std::string eirf = b + "/hydro_coeffs/excitation/impulse_response_fun/";
    out.Write(eirf + "f", {m, nh, nte}, ke, "Impulse response function", "");
    out.Write(eirf + "t", {nte, 1}, exc.t, "Time vector for the impulse response function", "s");
    out.Write(eirf + "w", {exc.w.size(), 1}, exc.w,
              "Interpolated frequencies used to compute the impulse response function", "rad/s");
    if (ss != nullptr) WriteStateSpace(*ss, rows, nm, rho, rad.t, b, &out);
    start += m;
  }
  f.Close();
}

LayoutDatabase ReadBemioH5(const std::string& path) {
  Nc f = Nc::Open(path);
  if (!f.HasGroup("simulation_parameters")) {
    throw InputError(path, 0, "simulation_parameters",
                     "not a BEMIO file: no simulation_parameters");
  }
  const Nc sim = f.Group("simulation_parameters", false);
  LayoutDatabase db;
  db.metadata.source = "bemio";
  db.metadata.source_file = path;
  db.MakeSingleGeometry();
  GeometryData& geo = db.geometries[0];
  HydroDatabase& h = geo.hydro;
  const double rho = sim.GetScalar("rho"), g = sim.GetScalar("g");
  h.environment.rho_kg_m3 = rho;
  h.environment.g_m_s2 = g;
  {
    int v = sim.VarId("water_depth");
    nc_type t;
    sim.Check(nc_inq_vartype(sim.id(), v, &t), "water_depth");
    h.environment.depth_m =
        t == NC_STRING ? std::numeric_limits<double>::infinity() : sim.GetScalar("water_depth");
  }
  h.omegas = sim.Get("w");
  for (double d : sim.Get("wave_dir")) h.headings.push_back(d * M_PI / 180.0);
  const size_t nw = h.omegas.size(), nh = h.headings.size();
  std::vector<std::string> mode_names;
  if (f.HasGroup("flapfarm")) {
    const Nc ff = f.Group("flapfarm", false);
    char* s = nullptr;
    ff.Check(nc_get_var_string(ff.id(), ff.VarId("mode_names"), &s), "mode_names");
    std::stringstream ss(s);
    nc_free_string(1, &s);
    std::string line;
    while (std::getline(ss, line)) mode_names.push_back(line);
  }
  // Bodies body1, body2, ... until one is missing.
  size_t nm = 0;
  std::vector<size_t> body_dofs;
  for (int body = 1; f.HasGroup("body" + std::to_string(body)); ++body) {
    const Nc props = f.Group("body" + std::to_string(body) + "/properties", false);
    char* s = nullptr;
    props.Check(nc_get_var_string(props.id(), props.VarId("name"), &s), "name");
    h.body_names.push_back(s);
    nc_free_string(1, &s);
    body_dofs.push_back(static_cast<size_t>(props.GetScalar("dof")));
    nm += body_dofs.back();
  }
  if (h.body_names.empty()) throw InputError(path, 0, "body1", "no body in the file");
  for (size_t body = 0; body < body_dofs.size(); ++body) {
    for (size_t k = 0; k < body_dofs[body]; ++k) {
      h.mode_bodies.push_back(static_cast<int>(body));
      if (mode_names.size() == nm) continue;
      const char* const rigid[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
      h.mode_names.push_back(h.body_names[body] + "__" +
                             (body_dofs[body] == 6 ? rigid[k] : "dof" + std::to_string(k + 1)));
    }
  }
  if (mode_names.size() == nm) h.mode_names = mode_names;
  h.added_mass.assign(nw, Eigen::MatrixXd::Zero(nm, nm));
  h.damping = h.added_mass;
  h.excitation.assign(nw, Eigen::MatrixXcd::Zero(nm, nh));
  h.froude_krylov = h.diffraction = h.excitation;
  h.haskind.assign(nw, Eigen::MatrixXcd());
  h.restoring = Eigen::MatrixXd::Zero(nm, nm);
  BemSummary summary;
  summary.termination = Termination::kSuccess;
  summary.message = "read from file";
  h.summaries.assign(nw, summary);
  Eigen::MatrixXd ainf = Eigen::MatrixXd::Zero(nm, nm);
  bool ainf_known = true;
  size_t start = 0;
  for (size_t body = 0; body < body_dofs.size(); ++body) {
    const size_t m = body_dofs[body];
    const Nc hc = f.Group("body" + std::to_string(body + 1) + "/hydro_coeffs", false);
    auto check = [&](const std::vector<double>& v, size_t n, const std::string& name) {
      if (v.size() != n) {
        throw InputError(
            path, 0, name,
            name + " has " + std::to_string(v.size()) + " values, expected " + std::to_string(n));
      }
    };
    const std::vector<double> a = hc.Group("added_mass", false).Get("all");
    const std::vector<double> b = hc.Group("radiation_damping", false).Get("all");
    check(a, m * nm * nw, "added_mass/all");
    check(b, m * nm * nw, "radiation_damping/all");
    for (size_t i = 0; i < m; ++i) {
      for (size_t j = 0; j < nm; ++j) {
        for (size_t w = 0; w < nw; ++w) {
          h.added_mass[w](start + i, j) = a[(i * nm + j) * nw + w] * rho;
          h.damping[w](start + i, j) = b[(i * nm + j) * nw + w] * rho * h.omegas[w];
        }
      }
    }
    const Nc amg = hc.Group("added_mass", false);
    if (amg.HasVar("inf_freq")) {
      const std::vector<double> ai = amg.Get("inf_freq");
      check(ai, m * nm, "added_mass/inf_freq");
      for (size_t i = 0; i < m; ++i) {
        for (size_t j = 0; j < nm; ++j) {
          ainf(start + i, j) = ai[i * nm + j] * rho;
          ainf_known = ainf_known && !std::isnan(ai[i * nm + j]);
        }
      }
    } else {
      ainf_known = false;
    }
    const std::vector<double> khs = hc.Get("linear_restoring_stiffness");
    check(khs, m * m, "linear_restoring_stiffness");
    for (size_t i = 0; i < m; ++i) {
      for (size_t j = 0; j < m; ++j) h.restoring(start + i, start + j) = khs[i * m + j] * rho * g;
    }
    const std::pair<std::string, std::vector<Eigen::MatrixXcd>*> parts[3] = {
        {"excitation", &h.excitation},
        {"excitation/froude-krylov", &h.froude_krylov},
        {"excitation/scattering", &h.diffraction}};
    for (const auto& [group, dst] : parts) {
      if (group != "excitation" && !hc.Group("excitation", false).HasGroup(group.substr(11))) {
        continue;
      }
      const Nc xg = hc.Group(group, false);
      const std::vector<double> re = xg.Get("re"), im = xg.Get("im");
      check(re, m * nh * nw, group + "/re");
      check(im, m * nh * nw, group + "/im");
      for (size_t i = 0; i < m; ++i) {
        for (size_t k = 0; k < nh; ++k) {
          for (size_t w = 0; w < nw; ++w) {
            const size_t o = (i * nh + k) * nw + w;
            (*dst)[w](start + i, k) = std::complex<double>(re[o], im[o]) * (rho * g);
          }
        }
      }
    }
    start += m;
  }
  if (ainf_known) geo.added_mass_infinite = ainf;
  if (f.HasGroup("flapfarm")) {
    const Nc ff = f.Group("flapfarm", false);
    if (ff.HasVar("mesh_fingerprint")) {
      char* s = nullptr;
      ff.Check(nc_get_var_string(ff.id(), ff.VarId("mesh_fingerprint"), &s), "mesh_fingerprint");
      geo.mesh_fingerprint = s;
      nc_free_string(1, &s);
    }
  }
  ValidateLayoutDatabase(db, path);
  return db;
}

// ---------------------------------------------------------------------------------------------

DatabaseFormat DetectFormat(const std::string& path) {
  const fs::path p(path);
  if (fs::is_directory(p) || p.extension() == ".tec") return DatabaseFormat::kNemoh;
  const std::string ext = p.extension().string();
  if (ext == ".1" || ext == ".3" || ext == ".hst" || ext == ".out") return DatabaseFormat::kWamit;
  char head[8] = {0};
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "", "cannot open the file");
    in.read(head, sizeof(head));
    if (in.gcount() < static_cast<std::streamsize>(sizeof(head))) std::fill(head, head + 8, 0);
  }
  const std::string magic(head, sizeof(head));
  const bool hdf5 = magic == std::string("\x89HDF\r\n\x1a\n", 8);
  const bool classic = magic.rfind("CDF", 0) == 0;
  const std::string foreign = "not a database this build can read (not netCDF/HDF5, .1, .tec)";
  // The libraries crash on some corrupt files: a file they cannot read in a child process is
  // never opened here (netcdf_guard.h).
  try {
    GuardNetcdfFile(path);
  } catch (const InputError&) {
    if (!hdf5 && !classic) throw InputError(path, 0, "", foreign);
    throw;
  }
  int id = 0;
  if (const int status = nc_open(path.c_str(), NC_NOWRITE, &id); status != NC_NOERR) {
    // A file that starts as HDF5 or classic netCDF but does not open is damaged, not foreign.
    if (hdf5 || classic) {
      std::error_code ec;
      throw InputError(path, 0, "",
                       std::string(hdf5 ? "an HDF5 (netCDF-4)" : "a classic netCDF") +
                           " file that cannot be read: truncated or corrupt (" +
                           std::to_string(fs::file_size(path, ec)) +
                           " bytes; netCDF: " + nc_strerror(status) + ")");
    }
    throw InputError(path, 0, "", foreign);
  }
  size_t len = 0;
  const bool flapfarm = nc_inq_attlen(id, NC_GLOBAL, "flapfarm_format", &len) == NC_NOERR;
  int var = 0, grp = 0;
  const bool capytaine = nc_inq_varid(id, "radiating_dof", &var) == NC_NOERR;
  const bool bemio = nc_inq_grp_ncid(id, "simulation_parameters", &grp) == NC_NOERR;
  nc_close(id);
  if (flapfarm) return DatabaseFormat::kFlapfarm;
  if (capytaine) return DatabaseFormat::kCapytaine;
  if (bemio) return DatabaseFormat::kBemio;
  throw InputError(path, 0, "", "a netCDF/HDF5 file, but not a flapfarm, Capytaine or BEMIO one");
}

LayoutDatabase ReadDatabase(const std::string& path, const PeerReadOptions& peer) {
  switch (DetectFormat(path)) {
    case DatabaseFormat::kFlapfarm:
      return ReadFlapfarmNetcdf(path);
    case DatabaseFormat::kCapytaine:
      return ReadCapytaineNetcdf(path);
    case DatabaseFormat::kBemio:
      return ReadBemioH5(path);
    case DatabaseFormat::kWamit:
      if (fs::path(path).extension() == ".out") return ReadWamitOut(path, peer);
      return ReadWamit(path, peer);
    case DatabaseFormat::kNemoh:
      return ReadNemoh(path, peer);
  }
  throw InputError(path, 0, "", "unknown format");
}

void WriteDatabase(const LayoutDatabase& db, const std::string& path, DatabaseFormat format,
                   int geometry) {
  switch (format) {
    case DatabaseFormat::kFlapfarm:
      if (geometry >= 0) {
        LayoutDatabase one = db;
        OneGeometry(db, geometry, path);
        one.geometries = {db.geometries[geometry]};
        one.layout_values = {db.layout_values[geometry]};
        WriteFlapfarmNetcdf(one, path);
      } else {
        WriteFlapfarmNetcdf(db, path);
      }
      return;
    case DatabaseFormat::kCapytaine:
      WriteCapytaineNetcdf(db, geometry, path);
      return;
    case DatabaseFormat::kBemio:
      WriteBemioH5(db, geometry, path);
      return;
    case DatabaseFormat::kWamit: {
      const fs::path p(path);
      const std::string ext = p.extension().string();
      WriteWamit(db, geometry,
                 ext == ".1" || ext == ".3" || ext == ".hst" ? (p.parent_path() / p.stem()).string()
                                                             : path);
      return;
    }
    default:
      throw InputError(path, 0, "format", ToString(format) + " files are read-only in flapfarm");
  }
}

std::string DescribeDatabase(const LayoutDatabase& db) {
  std::ostringstream s;
  s.precision(6);
  s << "source: " << db.metadata.source;
  if (!db.metadata.source_file.empty()) s << " (" << db.metadata.source_file << ")";
  s << "\n";
  if (!db.metadata.flapfarm_version.empty())
    s << "made by flapfarm " << db.metadata.flapfarm_version << "\n";
  if (!db.metadata.bem_options.empty()) s << "bem options: " << db.metadata.bem_options << "\n";
  s << "conventions: " << db.metadata.time_convention << ", " << db.metadata.units << "\n";
  if (db.geometries.empty()) return s.str() + "no geometry\n";
  const HydroDatabase& h = db.geometries[0].hydro;
  const Environment& e = h.environment;
  s << "environment: rho = " << e.rho_kg_m3 << " kg/m^3, g = " << e.g_m_s2
    << " m/s^2, depth = " << e.depth_m << " m\n";
  s << "layout: " << db.layout_parameter << ", " << db.GeometryCount() << " value(s):";
  for (double v : db.layout_values) s << " " << v;
  s << "\n";
  s << "omega: " << h.omegas.size() << " values, " << h.omegas.front() << " .. " << h.omegas.back()
    << " rad/s (periods " << 2 * M_PI / h.omegas.back() << " .. " << 2 * M_PI / h.omegas.front()
    << " s)\n";
  if (h.headings.empty()) {
    s << "headings: none (no excitation)\n";
  } else {
    s << "headings: " << h.headings.size() << " values, " << h.headings.front() * 180 / M_PI
      << " .. " << h.headings.back() * 180 / M_PI << " deg\n";
  }
  s << "bodies:";
  for (const std::string& b : h.body_names) s << " " << b;
  s << "\nmodes (" << h.ModeCount() << "):";
  for (const std::string& m : h.mode_names) s << " " << m;
  const GeometryData& g = db.geometries[0];
  s << "\nzero-frequency added mass: " << (g.added_mass_zero.size() ? "yes" : "no")
    << ", infinite-frequency added mass: " << (g.added_mass_infinite.size() ? "yes" : "no")
    << ", inertia: " << (g.inertia.size() ? "yes" : "no") << "\n";
  for (int k = 0; k < db.GeometryCount(); ++k) {
    if (!db.geometries[k].mesh_fingerprint.empty()) {
      s << "geometry " << k << " (" << db.layout_values[k] << "): mesh fingerprint "
        << db.geometries[k].mesh_fingerprint << "\n";
    }
  }
  return s.str();
}

}  // namespace flapfarm::hydro
