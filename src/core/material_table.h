// The coefficients of a pair of element types from words (pair_coeff arguments, lines of a
// material file), the mixing rule for pairs without their own line, and the table of a material
// file. LAMMPS-free, so that the parser is tested and fuzzed on its own.
#pragma once

#include "contact_params.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace planedem {

// A decimal number as LAMMPS's utils::is_double takes it: optional sign, digits with an
// optional point, optional exponent; no "inf", "nan" or hexadecimal.
inline bool is_decimal(const std::string &w)
{
  size_t k = 0, n = w.size();
  if (k < n && (w[k] == '+' || w[k] == '-')) ++k;
  size_t digits = 0;
  while (k < n && std::isdigit(static_cast<unsigned char>(w[k]))) ++k, ++digits;
  if (k < n && w[k] == '.') {
    ++k;
    while (k < n && std::isdigit(static_cast<unsigned char>(w[k]))) ++k, ++digits;
  }
  if (digits == 0) return false;
  if (k < n && (w[k] == 'e' || w[k] == 'E')) {
    ++k;
    if (k < n && (w[k] == '+' || w[k] == '-')) ++k;
    size_t exp_digits = 0;
    while (k < n && std::isdigit(static_cast<unsigned char>(w[k]))) ++k, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return k == n;
}

// The largest coefficient accepted: far beyond any material in any unit system, and far enough
// from overflow that forces, dashpots and energies (products of a few such numbers and lengths)
// stay finite.
constexpr double largest_coefficient = 1e100;

// The coefficients in a fixed order: kn ks zeta_n zeta_s mu c T E kratio (restart files, the
// parser); `rolling` and `slip_quadratic` are settings, not coefficients.
constexpr int coefficient_count = 9;

inline void to_array(const ContactParams &p, double v[coefficient_count])
{
  const double w[coefficient_count] = {p.kn,       p.ks,      p.zeta_n,  p.zeta_s, p.mu,
                                       p.cohesion, p.tension, p.modulus, p.kratio};
  for (int k = 0; k < coefficient_count; ++k) v[k] = w[k];
}

inline ContactParams from_array(const double v[coefficient_count])
{
  ContactParams p;
  double *fields[coefficient_count] = {&p.kn,       &p.ks,      &p.zeta_n,  &p.zeta_s, &p.mu,
                                       &p.cohesion, &p.tension, &p.modulus, &p.kratio};
  for (int k = 0; k < coefficient_count; ++k) *fields[k] = v[k];
  return p;
}

// Parses "kn ks zeta_n zeta_s mu c [tension T]", or the modulus form "modulus E kratio zeta_n
// zeta_s mu c [tension T]" (kn = E / (r_i + r_j) per contact, ks = kn / kratio); returns what
// is wrong, or "" (p is set only then).
inline std::string parse_coefficients(const std::vector<std::string> &words, ContactParams &p)
{
  const bool modulus = !words.empty() && words[0] == "modulus";
  const std::vector<std::string> w(words.begin() + (modulus ? 1 : 0), words.end());
  if (w.size() != 6 && w.size() != 8)
    return std::string(modulus ? "expected modulus E kratio" : "expected kn ks") +
           " zeta_n zeta_s mu c [tension T], found " + std::to_string(w.size()) + " values";
  static const char *const stiffness[] = {"kn", "ks", "zeta_n", "zeta_s", "mu", "c", "tension"};
  static const char *const moduli[] = {"E", "kratio", "zeta_n", "zeta_s", "mu", "c", "tension"};
  const char *const *names = modulus ? moduli : stiffness;
  double v[7];
  for (int k = 0; k < 7; ++k) {
    if (k == 6 && w.size() == 6) {
      v[6] = v[5];    // the tensile strength defaults to the cohesion
      break;
    }
    if (k == 6 && w[6] != "tension") return "unknown keyword " + w[6] + " (expected tension)";
    const std::string &word = w[k == 6 ? 7 : k];
    if (!is_decimal(word)) return std::string(names[k]) + " is not a number: " + word;
    v[k] = std::strtod(word.c_str(), nullptr);
    if (!(v[k] >= 0.0) || !std::isfinite(v[k]))
      return std::string(names[k]) + " must be a finite number >= 0, not " + word;
    if (v[k] > largest_coefficient)
      return std::string(names[k]) + " = " + word +
             " is out of range (at most 1e100): check the units";
  }
  if (!(v[0] > 0.0)) return std::string(names[0]) + " must be > 0";
  if (modulus && !(v[1] > 0.0))
    return "kratio must be > 0 (kn / ks; tangential no switches ks off)";
  const double all[coefficient_count] = {
      modulus ? 0.0 : v[0], modulus ? 0.0 : v[1], v[2], v[3], v[4], v[5], v[6],
      modulus ? v[0] : 0.0, modulus ? v[1] : 0.0};
  p = from_array(all);
  return "";
}

// Coefficients of a pair of types without their own: harmonic means of the stiffnesses (springs
// in series), geometric means of the damping ratios and friction, the weaker strength. Written
// without products of two coefficients, which under- or overflow for extreme values (a material
// mixed with itself keeps its coefficients whatever their size).
inline ContactParams mix(const ContactParams &a, const ContactParams &b)
{
  // (both forms mix alike: kn and E harmonically; ks = kn / kratio harmonically, which gives
  // kratio = E / ks of the mixture; a material of each form cannot be mixed: is_mixable)
  auto harmonic = [](double x, double y) {    // in a fixed order: symmetric to the last bit
    const double lo = std::min(x, y), hi = std::max(x, y);
    return hi > 0.0 ? 2.0 * lo * (hi / (lo + hi)) : 0.0;
  };
  auto geometric = [](double x, double y) { return x == y ? x : std::sqrt(x) * std::sqrt(y); };
  ContactParams m;
  m.kn = harmonic(a.kn, b.kn);
  m.ks = harmonic(a.ks, b.ks);
  m.zeta_n = geometric(a.zeta_n, b.zeta_n);
  m.zeta_s = geometric(a.zeta_s, b.zeta_s);
  m.mu = geometric(a.mu, b.mu);
  m.cohesion = std::min(a.cohesion, b.cohesion);
  m.tension = std::min(a.tension, b.tension);
  m.rolling = a.rolling && b.rolling;
  m.slip_quadratic = a.slip_quadratic || b.slip_quadratic;
  m.moment_work = a.moment_work || b.moment_work;
  if (a.modulus > 0.0 && b.modulus > 0.0) {
    m.modulus = harmonic(a.modulus, b.modulus);
    const double shear = harmonic(a.modulus / a.kratio, b.modulus / b.kratio);
    const double kratio = m.modulus / shear;
    // (extreme values overflow E / kratio: then the geometric mean of the ratios)
    m.kratio = a.modulus == b.modulus && a.kratio == b.kratio ? a.kratio
               : std::isfinite(kratio) && kratio > 0.0        ? kratio
                                                              : geometric(a.kratio, b.kratio);
  }
  return m;
}

// Two materials mix only if both give stiffnesses, or both the modulus form.
inline bool is_mixable(const ContactParams &a, const ContactParams &b)
{
  return (a.modulus > 0.0) == (b.modulus > 0.0);
}

// The coefficients of a material file by pairs of material names (both orders).
using MaterialTable = std::map<std::pair<std::string, std::string>, ContactParams>;

// Lines "name_a name_b kn ks zeta_n zeta_s mu c [tension T]"; '#' starts a comment. Returns
// what is wrong, with its line number ("line N: ..."), or "".
inline std::string read_material_lines(const std::string &content, MaterialTable &table)
{
  std::map<std::pair<std::string, std::string>, int> line_of;
  std::istringstream in(content);
  std::string raw;
  int lineno = 0;
  while (std::getline(in, raw)) {
    ++lineno;
    const std::string line = raw.substr(0, raw.find('#'));
    std::istringstream words_in(line);
    std::vector<std::string> words;
    for (std::string w; words_in >> w;) words.push_back(w);
    if (words.empty()) continue;
    const std::string where = "line " + std::to_string(lineno) + ": ";
    if (words.size() < 2) return where + "expected name_a name_b and coefficients";
    ContactParams p;
    const std::string why =
        parse_coefficients(std::vector<std::string>(words.begin() + 2, words.end()), p);
    if (!why.empty()) return where + why;
    auto seen = line_of.find({words[0], words[1]});
    if (seen != line_of.end())
      return where + "materials " + words[0] + " " + words[1] + " were given already on line " +
             std::to_string(seen->second);
    line_of[{words[0], words[1]}] = line_of[{words[1], words[0]}] = lineno;
    table[{words[0], words[1]}] = p;
    table[{words[1], words[0]}] = p;
  }
  return "";
}

}    // namespace planedem
