#include "hydro/bem/dense_lu.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "base/check.h"

// LAPACK and OpenBLAS entry points (Fortran calling convention: every argument by address, the
// length of each character argument appended). Declared here rather than through lapacke.h so
// that only the routines used are named and no Fortran complex type leaks in.
extern "C" {
void cgetrf_(const int* m, const int* n, std::complex<float>* a, const int* lda, int* ipiv,
             int* info);
void zgetrf_(const int* m, const int* n, std::complex<double>* a, const int* lda, int* ipiv,
             int* info);
void cgetrs_(const char* trans, const int* n, const int* nrhs, const std::complex<float>* a,
             const int* lda, const int* ipiv, std::complex<float>* b, const int* ldb, int* info,
             std::size_t trans_len);
void zgetrs_(const char* trans, const int* n, const int* nrhs, const std::complex<double>* a,
             const int* lda, const int* ipiv, std::complex<double>* b, const int* ldb, int* info,
             std::size_t trans_len);
void cgecon_(const char* norm, const int* n, const std::complex<float>* a, const int* lda,
             const float* anorm, float* rcond, std::complex<float>* work, float* rwork, int* info,
             std::size_t norm_len);
void zgecon_(const char* norm, const int* n, const std::complex<double>* a, const int* lda,
             const double* anorm, double* rcond, std::complex<double>* work, double* rwork,
             int* info, std::size_t norm_len);
void openblas_set_num_threads(int threads);
int openblas_get_num_threads();
int openblas_get_parallel();  // 0: sequential, 1: pthreads, 2: OpenMP
char* openblas_get_config();
}

namespace flapfarm::hydro {
namespace {

// Sets OpenBLAS's (and, in its OpenMP build, the calling thread's OpenMP) thread count for one
// scope and restores the previous one. Inside an OpenMP parallel region (independent problems
// solved side by side) it leaves the count alone: OpenBLAS's count is one global, which threads
// setting and restoring at once would leave wrong, and its OpenMP build runs a call made inside a
// parallel region on the calling thread anyway.
class BlasThreads {
 public:
  explicit BlasThreads(int threads) : active_(omp_in_parallel() == 0) {
    if (!active_) return;
    saved_ = openblas_get_num_threads();
    openblas_set_num_threads(std::max(1, threads));
  }
  ~BlasThreads() {
    if (active_) openblas_set_num_threads(saved_);
  }
  BlasThreads(const BlasThreads&) = delete;
  BlasThreads& operator=(const BlasThreads&) = delete;

 private:
  bool active_ = false;
  int saved_ = 1;
};

}  // namespace

bool DenseLu::Compute(const Eigen::MatrixXcd& a, bool single_precision, int threads) {
  FLAPFARM_CHECK(a.rows() == a.cols() && a.rows() > 0);
  FLAPFARM_CHECK(threads >= 1);
  n_ = static_cast<int>(a.rows());
  threads_ = threads;
  single_ = single_precision;
  pivots_.assign(n_, 0);
  rcond_ = 0.0;
  // The 1-norm of A (largest column sum), for the condition estimate, and the copy LAPACK
  // factorises in place: column by column on `threads` threads (serial, they were a few per cent
  // of a frequency of the pair; each column is summed alone, so the norm is the same for any
  // count).
  if (single_) {
    lu_double_.clear();
    lu_float_.resize(static_cast<size_t>(n_) * n_);
  } else {
    lu_float_.clear();
    lu_double_.resize(static_cast<size_t>(n_) * n_);
  }
  std::vector<double> column_sum(n_);
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (int j = 0; j < n_; ++j) {
    column_sum[j] = a.col(j).cwiseAbs().sum();
    const size_t offset = static_cast<size_t>(j) * n_;
    if (single_) {
      for (int i = 0; i < n_; ++i) lu_float_[offset + i] = std::complex<float>(a(i, j));
    } else {
      for (int i = 0; i < n_; ++i) lu_double_[offset + i] = a(i, j);
    }
  }
  const double anorm = *std::max_element(column_sum.begin(), column_sum.end());
  const char one = '1';
  int info = 0;
  BlasThreads scope(threads);
  if (single_) {
    cgetrf_(&n_, &n_, lu_float_.data(), &n_, pivots_.data(), &info);
    if (info != 0) return false;
    const float anorm_f = static_cast<float>(anorm);
    float rc = 0.0f;
    std::vector<std::complex<float>> work(2 * n_);
    std::vector<float> rwork(2 * n_);
    cgecon_(&one, &n_, lu_float_.data(), &n_, &anorm_f, &rc, work.data(), rwork.data(), &info, 1);
    rcond_ = rc;
  } else {
    zgetrf_(&n_, &n_, lu_double_.data(), &n_, pivots_.data(), &info);
    if (info != 0) return false;
    double rc = 0.0;
    std::vector<std::complex<double>> work(2 * n_);
    std::vector<double> rwork(2 * n_);
    zgecon_(&one, &n_, lu_double_.data(), &n_, &anorm, &rc, work.data(), rwork.data(), &info, 1);
    rcond_ = rc;
  }
  return true;
}

Eigen::MatrixXcd DenseLu::Solve(const Eigen::MatrixXcd& rhs) const {
  FLAPFARM_CHECK(rhs.rows() == n_ && n_ > 0);
  const int k = static_cast<int>(rhs.cols());
  const char no = 'N';
  int info = 0;
  BlasThreads scope(threads_);
  if (single_) {
    Eigen::MatrixXcf b = rhs.cast<std::complex<float>>();
    cgetrs_(&no, &n_, &k, lu_float_.data(), &n_, pivots_.data(), b.data(), &n_, &info, 1);
    FLAPFARM_CHECK(info == 0);
    return b.cast<std::complex<double>>();
  }
  Eigen::MatrixXcd b = rhs;
  zgetrs_(&no, &n_, &k, lu_double_.data(), &n_, pivots_.data(), b.data(), &n_, &info, 1);
  FLAPFARM_CHECK(info == 0);
  return b;
}

Eigen::MatrixXcd SolveDenseSystem(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& rhs,
                                  bool mixed_precision, int threads, double* rcond) {
  DenseLu lu;
  if (mixed_precision && lu.Compute(a, true, threads)) {
    Eigen::MatrixXcd x = lu.Solve(rhs);
    const double scale = rhs.norm();
    for (int iteration = 0; iteration < 8; ++iteration) {
      Eigen::MatrixXcd residual = rhs;
      residual.noalias() -= a * x;
      if (!residual.allFinite()) break;
      if (residual.norm() <= 1e-14 * scale) {
        *rcond = lu.ReciprocalCondition();
        return x;
      }
      x += lu.Solve(residual);
    }
  }
  if (!lu.Compute(a, false, threads)) {
    *rcond = 0.0;
    return Eigen::MatrixXcd::Constant(rhs.rows(), rhs.cols(),
                                      std::complex<double>(std::nan(""), 0.0));
  }
  *rcond = lu.ReciprocalCondition();
  return lu.Solve(rhs);
}

std::string DenseLuBackend() {
  const char* config = openblas_get_config();
  const int parallel = openblas_get_parallel();
  return std::string(config != nullptr ? config : "OpenBLAS") + (parallel == 2   ? " (OpenMP)"
                                                                 : parallel == 1 ? " (pthreads)"
                                                                                 : " (sequential)");
}

}  // namespace flapfarm::hydro
