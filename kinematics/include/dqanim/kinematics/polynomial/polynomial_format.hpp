#pragma once
/// \file
/// Real polynomials and dual quaternions as text, in the thesis's notation: "t^2 - 2 t + 3",
/// "1 + (-3/7 + 19/49ε)i + (8/7 - 46/49ε)j". The numbers are written by a function the caller
/// gives (rounded digits in messages, recognised fractions in `dqanim factor --format text`);
/// these functions only lay the terms out, from the text of each number: a leading '-' is its
/// sign, the text "0" a term left out and a magnitude "1" a unit factor left out.
///
/// Example:
///
///     const auto number = [](double x) {  // each coefficient's text, here printf's %g
///       char text[32];
///       std::snprintf(text, sizeof text, "%g", x);
///       return std::string(text);
///     };
///     const std::string p = formatPolynomial(std::vector<double>{3, -2, 1}, number);
///     // p == "t^2 - 2 t + 3"

#include <cstddef>
#include <string>
#include <vector>

#include "dqanim/kinematics/dual_quaternion.hpp"

namespace dqanim {

/// c_0 + c_1 t + … + c_n t^n written from the highest power: "t^2 - 2 t + 3", "-t", "0.5 t - 1".
///
/// Each coefficient is written by `number(c_i)` (a std::string, with '-' first when negative);
/// terms written "0" are left out (all of them: the polynomial is "0"), and so is a magnitude "1"
/// before a power of t ("t^2", not "1 t^2"). Signs join the terms as " + " / " - ".
template <class T, class NumberText>
std::string formatPolynomial(const std::vector<T>& c, const NumberText& number) {
  std::string out;
  for (std::size_t i = c.size(); i-- > 0;) {
    const std::string x = number(c[i]);
    if (x == "0" && !(i == 0 && out.empty())) continue;
    const bool negative = x.front() == '-';
    std::string term = negative ? x.substr(1) : x;
    if (i > 0) {
      if (term == "1") {
        term.clear();
      } else {
        term += ' ';
      }
      term += 't';
      if (i > 1) term.append("^").append(std::to_string(i));
    }
    out.append(out.empty() ? (negative ? "-" : "") : (negative ? " - " : " + ")).append(term);
  }
  return out.empty() ? "0" : out;
}

/// A dual quaternion the way the thesis writes it: each unit 1, i, j, k with its dual-number
/// coefficient a + bε written "a", "bε" or "(a + bε)", zero units left out and unit magnitudes
/// too, e.g. "1 + (-3/7 + 19/49ε)i + (8/7 - 46/49ε)j", "ε", "-j", "(1 - ε)k"; the zero dual
/// quaternion is "0". The eight numbers [w, x, y, z, dw, dx, dy, dz] are written by `number`, as
/// in formatPolynomial().
template <class T, class NumberText>
std::string formatDualQuaternion(const DualQuaternion<T>& q, const NumberText& number) {
  static const char* const kUnits[] = {"", "i", "j", "k"};
  const auto c = q.coefficients();
  const auto dualTerm = [](const std::string& magnitude) {
    return magnitude == "1" ? std::string("ε") : magnitude + "ε";
  };
  std::string out;
  for (int u = 0; u < 4; ++u) {
    const std::string a = number(c[u]);
    const std::string b = number(c[u + 4]);
    std::string term;
    bool negative = false;
    if (a == "0" && b == "0") continue;
    if (b == "0") {
      negative = a.front() == '-';
      term = negative ? a.substr(1) : a;
      if (u > 0 && term == "1") term.clear();
    } else if (a == "0") {
      negative = b.front() == '-';
      term = dualTerm(negative ? b.substr(1) : b);
    } else {
      term = "(";
      term.append(a);
      term.append(b.front() == '-' ? " - " : " + ");
      term.append(dualTerm(b.front() == '-' ? b.substr(1) : b));
      term.append(")");
    }
    term.append(kUnits[u]);
    out.append(out.empty() ? (negative ? "-" : "") : (negative ? " - " : " + ")).append(term);
  }
  return out.empty() ? "0" : out;
}

}  // namespace dqanim
