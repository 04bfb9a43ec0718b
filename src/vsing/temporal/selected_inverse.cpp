// CHOLMOD factorization (Eigen CholmodSupport) and selected inversion on the simplicial factor.
#include "vsing/temporal/selected_inverse.h"

#include <Eigen/CholmodSupport>
#include <algorithm>
#include <numeric>

namespace vsing::temporal {

namespace {
// Eigen's wrapper keeps the cholmod_factor protected: this subclass only exposes it read-only.
class ExposedLLT : public Eigen::CholmodSimplicialLLT<SparseMat, Eigen::Lower> {
 public:
  const cholmod_factor* factor() const { return m_cholmodFactor; }
};
}  // namespace

struct InformationFactor::Impl {
  ExposedLLT llt;
  int n = 0;
  // L copied in compressed columns, rows sorted, diagonal first.
  std::vector<int> colptr, rowind, perm;
  std::vector<double> lval;
};

InformationFactor::InformationFactor(const SparseMat& J_lower) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.n = static_cast<int>(J_lower.rows());
  m.llt.compute(J_lower);
  if (m.llt.info() != Eigen::Success)
    throw GeometryError("the batch information matrix is not positive definite (CHOLMOD): the trajectory's poses "
                        "are not all observable from the images and the motion prior");
  const cholmod_factor* L = m.llt.factor();
  if (L->is_super || !L->is_ll || L->xtype != CHOLMOD_REAL || L->itype != CHOLMOD_INT)
    throw Error("unexpected CHOLMOD factor type (expected a simplicial real LL' factor with int indices)");
  const int* Lp = static_cast<const int*>(L->p);
  const int* Li = static_cast<const int*>(L->i);
  const int* Lnz = static_cast<const int*>(L->nz);
  const double* Lx = static_cast<const double*>(L->x);
  const int* P = static_cast<const int*>(L->Perm);
  m.colptr.assign(m.n + 1, 0);
  for (int j = 0; j < m.n; ++j) m.colptr[j + 1] = m.colptr[j] + Lnz[j];
  m.rowind.resize(m.colptr[m.n]);
  m.lval.resize(m.colptr[m.n]);
  std::vector<std::pair<int, double>> tmp;
  for (int j = 0; j < m.n; ++j) {
    tmp.clear();
    for (int p = Lp[j]; p < Lp[j] + Lnz[j]; ++p) tmp.emplace_back(Li[p], Lx[p]);
    if (!std::is_sorted(tmp.begin(), tmp.end(), [](const auto& a, const auto& b) { return a.first < b.first; }))
      std::sort(tmp.begin(), tmp.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    if (tmp.empty() || tmp[0].first != j) throw Error("CHOLMOD factor column without its diagonal entry");
    for (std::size_t q = 0; q < tmp.size(); ++q) {
      m.rowind[m.colptr[j] + q] = tmp[q].first;
      m.lval[m.colptr[j] + q] = tmp[q].second;
    }
  }
  m.perm.assign(P, P + m.n);
}

InformationFactor::~InformationFactor() = default;

int InformationFactor::size() const { return impl_->n; }

VecX InformationFactor::solve(const VecX& b) const { return impl_->llt.solve(b); }

long InformationFactor::factor_nonzeros() const { return static_cast<long>(impl_->rowind.size()); }

std::vector<Mat6> InformationFactor::marginal_blocks() const {
  const Impl& m = *impl_;
  const int n = m.n;
  std::vector<double> sig(m.lval.size(), 0.0);
  std::vector<double> acc;
  for (int j = n - 1; j >= 0; --j) {
    const int p0 = m.colptr[j], p1 = m.colptr[j + 1];
    const int len = p1 - p0 - 1;  // off-diagonal entries
    const double ljj = m.lval[p0];
    acc.assign(len, 0.0);
    for (int q = 0; q < len; ++q) {
      const int k = m.rowind[p0 + 1 + q];
      const double Lkj = m.lval[p0 + 1 + q];
      // Merge rows i_m (m >= q) of column j with the pattern of column k, where Σ(i, k), i >= k, is stored.
      int pk = m.colptr[k];
      const int pk1 = m.colptr[k + 1];
      for (int mm = q; mm < len; ++mm) {
        const int i = m.rowind[p0 + 1 + mm];
        while (pk < pk1 && m.rowind[pk] < i) ++pk;
        if (pk == pk1 || m.rowind[pk] != i) throw Error("selected inversion: the factor pattern is not closed");
        const double s_ik = sig[pk];
        acc[mm] += s_ik * Lkj;
        if (mm != q) acc[q] += s_ik * m.lval[p0 + 1 + mm];
      }
    }
    double diag = 1.0 / (ljj * ljj);
    for (int q = 0; q < len; ++q) {
      sig[p0 + 1 + q] = -acc[q] / ljj;
      diag -= sig[p0 + 1 + q] * m.lval[p0 + 1 + q] / ljj;
    }
    sig[p0] = diag;
  }
  // Σ of the original matrix: Σ_J(a, b) = Σ_perm(pinv[a], pinv[b]) (CHOLMOD: row i of P J Pᵀ is row Perm[i] of J).
  std::vector<int> pinv(n);
  for (int i = 0; i < n; ++i) pinv[m.perm[i]] = i;
  auto lookup = [&](int a, int b) {
    int r = pinv[a], c = pinv[b];
    if (r < c) std::swap(r, c);
    const auto first = m.rowind.begin() + m.colptr[c], last = m.rowind.begin() + m.colptr[c + 1];
    const auto it = std::lower_bound(first, last, r);
    if (it == last || *it != r) throw Error("selected inversion: a diagonal-block entry is outside the factor pattern");
    return sig[it - m.rowind.begin()];
  };
  const int N = n / 6;
  std::vector<Mat6> out(N);
  for (int k = 0; k < N; ++k)
    for (int c = 0; c < 6; ++c)
      for (int r = c; r < 6; ++r) out[k](r, c) = out[k](c, r) = lookup(6 * k + r, 6 * k + c);
  return out;
}

}  // namespace vsing::temporal
