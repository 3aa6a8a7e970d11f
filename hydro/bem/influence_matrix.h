#ifndef FLAPFARM_HYDRO_BEM_INFLUENCE_MATRIX_H_
#define FLAPFARM_HYDRO_BEM_INFLUENCE_MATRIX_H_

// Influence matrices of a constant-strength source distribution on flat panels, collocated at the
// panel centroids. With phi(x) = -(1/4 pi) int sigma G dS:
//   phi_i       = sum_j S_ij sigma_j,   S_ij = -(1/4 pi) int_j G(x_i, xi) dS,
//   dphi/dn_i   = sum_j D_ij sigma_j,   D_ij = delta_ij / 2 - (1/4 pi) n_i . grad_x int_j G dS,
// (n into the fluid; the 1/2 is the jump of the single layer's normal derivative on the fluid
// side, the principal value of the flat self panel's Rankine part being zero).
// The Rankine source and every image of green.Images() are integrated exactly over the panel
// (rankine_panel.h) when the collocation point is closer than rankine_near_factor panel
// diameters, by the one-point rule beyond; the wave part by an order x order Gauss rule when
// the collocation point is closer than wave_near_factor diameters to the panel's mirror image
// in z = 0 (where W has its logarithmic singularity), by the one-point rule beyond.
// Flat panels: a quad's vertices are first projected onto the plane through its centroid normal
// to its normal, so every collocation point lies on its own (planar) panel.
// Flux test: on a curved hull, centroid collocation of the normal derivative has an O(h) error
// (flat neighbours tilted by h / R at distance h / 2 give a normal velocity at the centroid that
// differs by O(h / R) from its mean over the panel; measured on a sphere: A +4.7 % at 384 panels,
// +2.7 % at 1536). Within flux_test_factor source diameters, and only between panels meeting at
// less than flux_test_max_angle_deg, the Rankine parts' normal derivative is therefore averaged
// over the target panel (the equation becomes the flux through panel i, a constant-test
// Galerkin row): the sphere is then within 0.3 % at 384 panels. At sharp edges (box corners) the
// centroid is kept, so box meshes give exactly the NEMOH / Capytaine collocation values. Lid
// sources (Panel::is_lid) are always flux-tested: mixing a tested hull with centroid values of
// the lid's strongly varying near field cost 3 % in the hemisphere's surge damping.
// Assembly is by columns (one source panel per task), parallel with OpenMP.

#include <Eigen/Core>
#include <array>
#include <complex>
#include <memory>
#include <vector>

#include "hydro/green/green_function.h"
#include "hydro/mesh/mesh.h"

namespace flapfarm::hydro {

struct InfluenceOptions {
  double rankine_near_factor = 6.0;  // [-] panel diameters
  double wave_near_factor = 3.0;     // [-] panel diameters
  int wave_quadrature_order = 3;     // Gauss points per direction for near wave parts
  // Flux test of the Rankine parts' normal derivative: within this many source diameters the
  // gradient is averaged over the target panel (order x order Gauss points) instead of taken at
  // its centroid; 0 disables it. See the header comment.
  double flux_test_factor = 0.0;  // [-] panel diameters
  int flux_test_order = 4;        // Gauss points per direction on the target panel
  // Only between panels whose normals differ by less than this: a smooth surface. At sharp
  // edges (a box's corners) the centroid is kept, as NEMOH and Capytaine do.
  double flux_test_max_angle_deg = 30.0;  // [deg]
  int threads = 0;                        // 0: OpenMP default
  // Which parts of G to assemble (the Rankine parts do not depend on the frequency, so a sweep
  // can assemble them once); the 1/2 of the diagonal goes with the Rankine part.
  bool include_rankine = true;
  bool include_wave = true;
};

// Bodies among the panels that are translated copies of an earlier body: both Green functions
// depend on the two points only through their horizontal distance and their depths, and the
// near / far rules and the flux test only on relative positions, so every entry between two
// panels of one copy equals the entry between the two original panels, and the copy's self
// blocks need not be computed again (issue 4: the two flaps of a device are one mesh placed
// twice). original[i] is the panel that panel i translates (-1: i is not in a copy), group[i]
// the copy it belongs to (-1: none); two panels i, j share an entry with
// (original[i], original[j]) when both are in one group.
struct PanelCopies {
  std::vector<int> original;
  std::vector<int> group;
  int CopiedPanelCount() const;
};

// *m += rankine (as its real part), column by column on `threads` threads: the cached,
// frequency-independent Rankine part of an influence matrix added to the wave part assembled at
// a frequency (the same sums for any thread count). Precondition: equal sizes.
void AddRankinePart(const Eigen::MatrixXd& rankine, int threads, Eigen::MatrixXcd* m);

// Finds the copies: body[i] names panel i's body; a body is a copy of an earlier one (itself not
// a copy) when it has as many panels and each panel (vertices, centroid, normal, area, vertex
// count, lid flag) is the earlier body's panel of the same rank moved by one horizontal offset,
// within tolerance_m. x_only: the offset must also have no y component (needed with the y = 0
// mirror images: the mirror of a copy is then the copy of the mirror).
PanelCopies FindTranslatedCopies(const std::vector<const Panel*>& panels,
                                 const std::vector<int>& body, bool x_only, double tolerance_m);

// Fills *s and *d (resized to N x N) for the N panels. mirror_sign = 0: plain assembly. For
// the y = 0 symmetry, pass the half mesh's panels and mirror_sign = +1 (symmetric) or -1
// (antisymmetric): each entry then adds mirror_sign times the influence of panel j's mirror
// image in y = 0. copies (may be null): translated bodies whose blocks are copied, not computed
// (from FindTranslatedCopies with x_only when mirror_sign != 0).
void AssembleInfluenceMatrices(const std::vector<const Panel*>& panels, const GreenFunction& green,
                               const InfluenceOptions& options, int mirror_sign,
                               const PanelCopies* copies, Eigen::MatrixXcd* s, Eigen::MatrixXcd* d);

// The symmetric (+) and antisymmetric (-) half problems of a mesh symmetric about y = 0 in one
// pass: `panels` is the y > 0 half; each entry is the influence of panel j plus (minus) that of
// its mirror image. Same as two AssembleInfluenceMatrices calls with mirror_sign +1 and -1, at
// the cost of one. copies: as for AssembleInfluenceMatrices (x_only).
void AssembleSymmetricInfluenceMatrices(const std::vector<const Panel*>& panels,
                                        const GreenFunction& green, const InfluenceOptions& options,
                                        const PanelCopies* copies, Eigen::MatrixXcd* s_symmetric,
                                        Eigen::MatrixXcd* d_symmetric,
                                        Eigen::MatrixXcd* s_antisymmetric,
                                        Eigen::MatrixXcd* d_antisymmetric);

// The four quarter problems of a mesh symmetric about y = 0 and about the plane x = x_plane [m]
// (two identical, fore-aft symmetric flaps: the mirror in x_plane swaps them), in one pass:
// `panels` is the quarter y > 0, x < x_plane; problem k has signs s_y = (k & 1 ? -1 : +1) and
// s_x = (k & 2 ? -1 : +1), and each entry is the influence of panel j plus s_y times that of its
// mirror in y = 0, s_x times that of its mirror in x = x_plane and s_y s_x times that of its
// image in both (a rotation by pi about the vertical line x = x_plane, y = 0). Each problem has
// a quarter of the unknowns (a sixteenth of the LU) and the pass costs half of
// AssembleSymmetricInfluenceMatrices on the y > 0 half, as NEMOH's and WAMIT's two symmetry
// planes (WAMIT ISX / ISY) do.
void AssembleQuarterInfluenceMatrices(const std::vector<const Panel*>& panels,
                                      const GreenFunction& green, const InfluenceOptions& options,
                                      double x_plane, std::array<Eigen::MatrixXcd, 4>* s,
                                      std::array<Eigen::MatrixXcd, 4>* d);

// Entries of S and D one at a time, for methods that never form the whole matrices (the
// compressed coupling blocks of bem/aca.h): exactly the values AssembleInfluenceMatrices stores
// with mirror_sign = 0 (the same near / far rules and flux test). The evaluator prepares every
// panel as a source once; it borrows `panels`, `green` and `options`, which must outlive it.
// Its const methods are thread-safe.
class InfluenceEntries {
 public:
  InfluenceEntries(const std::vector<const Panel*>& panels, const GreenFunction& green,
                   const InfluenceOptions& options);
  ~InfluenceEntries();
  InfluenceEntries(const InfluenceEntries&) = delete;
  InfluenceEntries& operator=(const InfluenceEntries&) = delete;
  // S_ij and D_ij for panel indices i, j.
  void Entry(int i, int j, std::complex<double>* s, std::complex<double>* d) const;
  // The dense block rows x cols of S and D (resized).
  void Block(const std::vector<int>& rows, const std::vector<int>& cols, Eigen::MatrixXcd* s,
             Eigen::MatrixXcd* d) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flapfarm::hydro

#endif  // FLAPFARM_HYDRO_BEM_INFLUENCE_MATRIX_H_
