#include "dqanim/kinematics/polynomial/real_polynomial.hpp"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "dqanim/common/assert.hpp"

// The root finders of real_polynomial.hpp, for double. The bodies are the former header
// templates with T = double (the alias keeps them as they were written), so every result is the
// same as before, bit for bit.
namespace dqanim {

namespace {
using T = double;
}  // namespace

Result<std::vector<std::complex<double>>> polynomialRoots(const RealPolynomiald& polynomial,
                                                          int newton_steps) {
  using Complex = std::complex<T>;
  using std::abs;
  using std::pow;
  const RealPolynomial<T> p = polynomial.trimmed();
  const int m = p.degree();
  DQANIM_ASSERT(m >= 1, "dqanim::polynomialRoots(): the polynomial is constant");
  for (const T& c : p.coefficients()) {
    if (!std::isfinite(c)) return Error{"a coefficient of the polynomial is not finite"};
  }
  std::vector<Complex> roots;
  roots.reserve(static_cast<std::size_t>(m));
  // Roots at zero (c0 = c1 = … = 0) are split off exactly.
  int zeros = 0;
  while (zeros < m && p[static_cast<std::size_t>(zeros)] == T(0)) ++zeros;
  for (int i = 0; i < zeros; ++i) roots.emplace_back(T(0), T(0));
  const int k = m - zeros;
  if (k == 0) return roots;
  const T lead = p.leading();
  // s = |c_zeros / c_m|^{1/k}: the geometric mean of the moduli of the non-zero roots.
  const T s = pow(abs(p[static_cast<std::size_t>(zeros)] / lead), T(1) / T(k));
  // Companion matrix of u^k + Σ a_j u^j with a_j = c_{j+zeros} s^{j−k} / c_m (Frobenius form:
  // ones on the subdiagonal, −a_j in the last column).
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> companion =
      Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>::Zero(k, k);
  for (int j = 1; j < k; ++j) companion(j, j - 1) = T(1);
  for (int j = 0; j < k; ++j) {
    companion(j, k - 1) = -p[static_cast<std::size_t>(j + zeros)] / lead * pow(s, T(j - k));
  }
  if (!companion.allFinite() || !(s > T(0)) || !(s < std::numeric_limits<T>::infinity())) {
    return Error{"the ratios of the polynomial's coefficients leave the range of floating point"};
  }
  // The Frobenius companion matrix is already upper Hessenberg, so the real Schur form starts from
  // it directly (no Hessenberg reduction, no Schur vectors).
  Eigen::RealSchur<Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>> schur(k);
  schur.computeFromHessenberg(companion, companion, false);
  if (schur.info() != Eigen::Success) {
    return Error{"the eigenvalue iteration for the roots did not converge"};
  }
  const auto& quasi = schur.matrixT();
  std::vector<Complex> eigenvalues;
  for (int i = 0; i < k; ++i) {
    if (i == k - 1 || quasi(i + 1, i) == T(0)) {
      eigenvalues.emplace_back(quasi(i, i), T(0));
      continue;
    }
    // A 2×2 block [a b; c d]: eigenvalues (a + d)/2 ± sqrt(((a − d)/2)² + bc).
    const T a = quasi(i, i), b = quasi(i, i + 1), c = quasi(i + 1, i), d = quasi(i + 1, i + 1);
    const T half = (a - d) / T(2), mean = (a + d) / T(2);
    const T disc = half * half + b * c;
    if (disc >= T(0)) {
      using std::sqrt;
      const T r = sqrt(disc);
      eigenvalues.emplace_back(mean + r, T(0));
      eigenvalues.emplace_back(mean - r, T(0));
    } else {
      using std::sqrt;
      const T r = sqrt(-disc);
      eigenvalues.emplace_back(mean, r);
      eigenvalues.emplace_back(mean, -r);
    }
    ++i;
  }
  for (const Complex& eigenvalue : eigenvalues) {
    Complex z = eigenvalue * s;
    if (!std::isfinite(z.real()) || !std::isfinite(z.imag())) {
      return Error{"a root of the polynomial is beyond the range of floating point"};
    }
    // Newton polishing on the original polynomial, p and p′ by one Horner pass:
    // z ← z − p(z)/p′(z) while |p| decreases and the step is above 4ε|z|.
    const auto evaluate = [&p](const Complex& x, Complex& derivative) {
      Complex value(p.leading());
      derivative = Complex(0);
      for (std::size_t i = static_cast<std::size_t>(p.degree()); i-- > 0;) {
        derivative = derivative * x + value;
        value = value * x + p[i];
      }
      return value;
    };
    Complex dz;
    Complex value = evaluate(z, dz);
    T residual = std::norm(value);
    for (int step = 0; step < newton_steps && residual > T(0) && dz != Complex(0); ++step) {
      const Complex delta = value / dz;
      const Complex next = z - delta;
      Complex next_dz;
      const Complex next_value = evaluate(next, next_dz);
      const T next_residual = std::norm(next_value);
      if (!(next_residual < residual)) break;
      z = next;
      value = next_value;
      dz = next_dz;
      residual = next_residual;
      if (std::norm(delta) <= T(16) * std::numeric_limits<T>::epsilon() *
                                  std::numeric_limits<T>::epsilon() * std::norm(z)) {
        break;
      }
    }
    roots.push_back(z);
  }
  return roots;
}

void refineQuadraticFactors(const RealPolynomiald& p, std::vector<QuadraticFactor<double>>& factors,
                            int iterations) {
  using std::abs;
  using std::sqrt;
  const std::size_t n = factors.size();
  const std::size_t m = 2 * n;
  if (n == 0) return;
  const RealPolynomial<T> target = p * (T(1) / p.leading());
  auto residualOf = [&](const std::vector<QuadraticFactor<T>>& f,
                        Eigen::Matrix<T, Eigen::Dynamic, 1>& r) {
    RealPolynomial<T> prod({T(1)});
    for (const QuadraticFactor<T>& q : f) prod = prod * q.polynomial();
    r.resize(static_cast<Eigen::Index>(m));
    T worst(0);
    for (std::size_t k = 0; k < m; ++k) {
      r[static_cast<Eigen::Index>(k)] = target[k] - prod[k];
      worst = std::max(worst, abs(r[static_cast<Eigen::Index>(k)]));
    }
    return worst;
  };
  Eigen::Matrix<T, Eigen::Dynamic, 1> r;
  T worst = residualOf(factors, r);
  for (int it = 0; it < iterations && worst > T(0); ++it) {
    // Prefix and suffix products give Q_j = L_j R_j.
    std::vector<RealPolynomial<T>> left(n + 1, RealPolynomial<T>({T(1)}));
    std::vector<RealPolynomial<T>> right(n + 1, RealPolynomial<T>({T(1)}));
    for (std::size_t j = 0; j < n; ++j) left[j + 1] = left[j] * factors[j].polynomial();
    for (std::size_t j = n; j-- > 0;) right[j] = right[j + 1] * factors[j].polynomial();
    Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> jac(static_cast<Eigen::Index>(m),
                                                         static_cast<Eigen::Index>(m));
    jac.setZero();
    for (std::size_t j = 0; j < n; ++j) {
      const RealPolynomial<T> q = left[j] * right[j + 1];
      for (std::size_t k = 0; k < m; ++k) {
        jac(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(2 * j)) = q[k];
        if (k >= 1)
          jac(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(2 * j + 1)) = q[k - 1];
      }
    }
    const Eigen::Matrix<T, Eigen::Dynamic, 1> delta = jac.partialPivLu().solve(r);
    if (!delta.allFinite()) return;
    std::vector<QuadraticFactor<T>> next = factors;
    for (std::size_t j = 0; j < n; ++j) {
      next[j].c0 += delta[static_cast<Eigen::Index>(2 * j)];
      next[j].c1 += delta[static_cast<Eigen::Index>(2 * j + 1)];
      const T disc = next[j].c0 - next[j].c1 * next[j].c1 / T(4);
      if (!(disc > T(0))) return;  // would leave the irreducible quadratics: keep what we have
      next[j].root = std::complex<T>(-next[j].c1 / T(2), sqrt(disc));
    }
    Eigen::Matrix<T, Eigen::Dynamic, 1> r_next;
    const T worst_next = residualOf(next, r_next);
    if (!(worst_next < worst)) return;
    factors = std::move(next);
    r = std::move(r_next);
    worst = worst_next;
  }
}

namespace {

using Complex = std::complex<T>;

/// max(1, |z|): the scale root tolerances are relative to.
T rootScale(const Complex& z) { return std::max(T(1), std::abs(z)); }

/// The roots of a real polynomial paired with their conjugates: largest |Im| first, each with the
/// unpaired root nearest to its conjugate; each pair averaged into its upper half-plane
/// representative z = (z_a + z̄_b)/2.
std::vector<Complex> conjugatePairs(std::vector<Complex> roots) {
  using std::abs;
  std::sort(roots.begin(), roots.end(),
            [](const Complex& a, const Complex& b) { return abs(a.imag()) > abs(b.imag()); });
  std::vector<bool> used(roots.size(), false);
  std::vector<Complex> pairs;
  for (std::size_t i = 0; i < roots.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    std::size_t best = roots.size();
    T best_distance = std::numeric_limits<T>::infinity();
    for (std::size_t j = 0; j < roots.size(); ++j) {
      if (used[j]) continue;
      const T d = abs(roots[j] - std::conj(roots[i]));
      if (d < best_distance) {
        best_distance = d;
        best = j;
      }
    }
    DQANIM_ASSERT(best < roots.size(), "dqanim::normPolynomialQuadraticFactors(): odd root count");
    used[best] = true;
    Complex z = (roots[i] + std::conj(roots[best])) / T(2);
    if (z.imag() < T(0)) z = std::conj(z);
    pairs.push_back(z);
  }
  return pairs;
}

/// Single-linkage groups of `members` (indices into `z`) whose roots lie within `tolerance`
/// (relative) of one another.
std::vector<std::vector<std::size_t>> linkClusters(const std::vector<std::size_t>& members,
                                                   const std::vector<Complex>& z, T tolerance) {
  std::vector<std::vector<std::size_t>> groups;
  std::vector<bool> taken(members.size(), false);
  for (std::size_t i = 0; i < members.size(); ++i) {
    if (taken[i]) continue;
    taken[i] = true;
    std::vector<std::size_t> group{members[i]};
    for (std::size_t g = 0; g < group.size(); ++g) {
      for (std::size_t j = 0; j < members.size(); ++j) {
        if (taken[j]) continue;
        const Complex& za = z[group[g]];
        const Complex& zb = z[members[j]];
        if (std::abs(za - zb) <= tolerance * std::max(rootScale(za), rootScale(zb))) {
          taken[j] = true;
          group.push_back(members[j]);
        }
      }
    }
    groups.push_back(std::move(group));
  }
  return groups;
}

/// The mean of a group of roots of p, polished by Newton on p^{(k−1)} (where a k-fold root is
/// simple).
Complex polishedMean(const RealPolynomial<T>& p, const std::vector<Complex>& z,
                     const std::vector<std::size_t>& group) {
  Complex mean(0);
  for (std::size_t i : group) mean += z[i];
  mean /= T(group.size());
  RealPolynomial<T> q = p;
  for (std::size_t i = 1; i < group.size(); ++i) q = q.derivative();
  const RealPolynomial<T> dq = q.derivative();
  T residual = std::abs(q(mean));
  for (int step = 0; step < 6 && residual > T(0); ++step) {
    const Complex d = dq(mean);
    if (d == Complex(0)) break;
    const Complex next = mean - q(mean) / d;
    const T next_residual = std::abs(q(next));
    if (!(next_residual < residual)) break;
    mean = next;
    residual = next_residual;
  }
  return mean;
}

/// Σ |c_i| |z|^i: the size |p(z)| is judged against.
T evaluationScale(const RealPolynomial<T>& p, const Complex& z) {
  T sum(0), power(1);
  for (T c : p.coefficients()) {
    sum += std::abs(c) * power;
    power *= std::abs(z);
  }
  return sum;
}

/// The complex pairs merged into factors with multiplicities: single linkage at the wide
/// tolerance; a wide cluster of k pairs is accepted as one k-fold factor only if its polished mean
/// is verified to be a root (|p(z)| ≤ tolerances.verify · Σ|c_i||z|^i); otherwise it is split
/// again at the narrow tolerance (unverified).
std::vector<std::pair<Complex, int>> mergeClusters(const RealPolynomial<T>& p,
                                                   const std::vector<Complex>& pairs,
                                                   const RootTolerances<T>& tolerances) {
  std::vector<std::size_t> everything(pairs.size());
  for (std::size_t i = 0; i < everything.size(); ++i) everything[i] = i;
  std::vector<std::pair<Complex, int>> merged;  // root, multiplicity
  for (const auto& wide : linkClusters(everything, pairs, tolerances.cluster_wide)) {
    if (wide.size() > 1) {
      const Complex z = polishedMean(p, pairs, wide);
      if (std::abs(p(z)) <= tolerances.verify * evaluationScale(p, z)) {
        merged.emplace_back(z, static_cast<int>(wide.size()));
        continue;
      }
    }
    for (const auto& narrow : linkClusters(wide, pairs, tolerances.cluster)) {
      merged.emplace_back(narrow.size() > 1 ? polishedMean(p, pairs, narrow) : pairs[narrow[0]],
                          static_cast<int>(narrow.size()));
    }
  }
  return merged;
}

/// Sorts the quadratic factors by Re z, then Im z, and sets the separation measures. Real parts
/// equal to ~9 digits (relative to the largest root) count as equal, so that rounding does not
/// decide the order of factors with equal real parts; the rounded key keeps the comparison a
/// strict weak ordering.
void sortAndMeasure(NormPolynomialFactors<T>& result) {
  T largest(1);
  for (const QuadraticFactor<T>& f : result.quadratics) {
    largest = std::max(largest, std::abs(f.root));
  }
  const T grid = T(1e-9) * largest;
  std::sort(result.quadratics.begin(), result.quadratics.end(),
            [grid](const QuadraticFactor<T>& a, const QuadraticFactor<T>& b) {
              const long long ka = std::llround(a.root.real() / grid);
              const long long kb = std::llround(b.root.real() / grid);
              if (ka != kb) return ka < kb;
              return a.root.imag() < b.root.imag();
            });
  for (std::size_t i = 0; i < result.quadratics.size(); ++i) {
    const Complex& zi = result.quadratics[i].root;
    result.distance_to_real_axis =
        std::min(result.distance_to_real_axis, zi.imag() / rootScale(zi));
    for (std::size_t j = i + 1; j < result.quadratics.size(); ++j) {
      const Complex& zj = result.quadratics[j].root;
      result.separation =
          std::min(result.separation, std::abs(zi - zj) / std::max(rootScale(zi), rootScale(zj)));
    }
  }
}

}  // namespace

Result<NormPolynomialFactors<double>> normPolynomialQuadraticFactors(
    const RealPolynomiald& polynomial, const RootTolerances<double>& tolerances) {
  const RealPolynomial<T> p = polynomial.trimmed();
  DQANIM_ASSERT(p.degree() >= 2 && p.degree() % 2 == 0,
                "dqanim::normPolynomialQuadraticFactors(): the degree is not even and positive");
  Result<std::vector<Complex>> found = polynomialRoots(p);
  if (!found) return found.error();
  const std::vector<Complex> pairs = conjugatePairs(std::move(found).value());
  NormPolynomialFactors<T> result;
  // Real roots.
  std::vector<Complex> complex_pairs;
  for (const Complex& z : pairs) {
    if (z.imag() <= tolerances.real * rootScale(z)) {
      result.real_roots.push_back(z.real());
    } else {
      complex_pairs.push_back(z);
    }
  }
  std::sort(result.real_roots.begin(), result.real_roots.end());
  for (const auto& [z, k] : mergeClusters(p, complex_pairs, tolerances)) {
    if (k > 1) result.has_repeated = true;
    QuadraticFactor<T> f;
    f.root = z;
    f.c1 = T(-2) * z.real();
    f.c0 = std::norm(z);
    f.multiplicity = k;
    result.quadratics.push_back(f);
  }
  if (!result.has_repeated &&
      2 * result.quadratics.size() == static_cast<std::size_t>(p.degree())) {
    refineQuadraticFactors(p, result.quadratics);
  }
  sortAndMeasure(result);
  return result;
}

}  // namespace dqanim
