// Seeded random driver of the coefficient parser and the material-file reader
// (src/core/material_table.h): random words (numbers near every limit, signs, exponents,
// "inf", "nan", hexadecimal, garbage, the tension keyword anywhere) and random files built of
// such lines, comments and repeated materials. It checks that nothing crashes, that every
// accepted set of coefficients is in range and equals an independent reading of its words, that
// every refusal says why (with the line number for files), and that the mixing rule keeps
// coefficients in range, symmetric and a material mixed with itself unchanged.
//   fuzz_coefficients [--executions N] [--seed S]
#include "material_table.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace planedem;

namespace {

std::mt19937_64 rng;

std::string random_word()
{
  static const char *const special[] = {
      "0",   "-0",    "1e100", "1.0000001e100", "1e101",  "1e308", "1e309",   "-1e-300",
      "inf", "nan",   "-inf",  "0x10",          "1e",     "e5",    ".",       "-",
      "+.5", "5.",    ".5e-3", "1..2",          "1e+",    "",      "tension", "abc",
      "1,5", "2e3e4", "+",     "00012",         "1e0100", "9"};
  std::uniform_int_distribution<int> pick(0, 9);
  const int kind = pick(rng);
  if (kind < 3)
    return special[std::uniform_int_distribution<size_t>(0, sizeof(special) / sizeof(*special) -
                                                                1)(rng)];
  std::uniform_real_distribution<double> U(0.0, 1.0);
  char buf[64];
  const double mag = std::pow(10.0, -320.0 + 640.0 * U(rng));
  std::snprintf(buf, sizeof buf, kind < 5 ? "%g" : (kind < 8 ? "%.17g" : "%e"),
                (U(rng) < 0.1 ? -1.0 : 1.0) * mag);
  return buf;
}

std::vector<std::string> random_words()
{
  std::uniform_int_distribution<int> count(0, 10);
  std::vector<std::string> w(count(rng));
  for (auto &x : w) x = random_word();
  if (w.size() == 8 && std::uniform_int_distribution<int>(0, 1)(rng)) w[6] = "tension";
  if (w.size() >= 6 && std::uniform_int_distribution<int>(0, 2)(rng) == 0)
    for (size_t k = 0; k < w.size() && k < 6; ++k) w[k] = "1.5e3";    // mostly valid
  if (std::uniform_int_distribution<int>(0, 3)(rng) == 0) w.insert(w.begin(), "modulus");
  return w;
}

bool in_range(const ContactParams &p)
{
  for (double v :
       {p.kn, p.ks, p.zeta_n, p.zeta_s, p.mu, p.cohesion, p.tension, p.modulus, p.kratio})
    if (!(std::isfinite(v) && v >= 0.0 && v <= largest_coefficient)) return false;
  return p.modulus > 0.0 ? p.kratio > 0.0 && p.kn == 0.0 : p.kn > 0.0;
}

int failures = 0;
void fail(const std::string &what)
{
  if (++failures <= 10) std::fprintf(stderr, "FAIL: %s\n", what.c_str());
}

std::string joined(const std::vector<std::string> &w)
{
  std::string s;
  for (const auto &x : w) s += "[" + x + "]";
  return s;
}

void check_words(const std::vector<std::string> &w)
{
  ContactParams p;
  p.kn = -1.0;    // must stay untouched on refusal
  const std::string why = parse_coefficients(w, p);
  if (!why.empty()) {
    if (p.kn != -1.0) fail("refused but changed the coefficients: " + joined(w));
    return;
  }
  if (!in_range(p)) fail("accepted out of range: " + joined(w));
  // an independent reading: the words are decimal numbers, strtod gives their values
  const bool modulus = w[0] == "modulus";
  const std::vector<std::string> v(w.begin() + (modulus ? 1 : 0), w.end());
  if (v.size() != 6 && v.size() != 8) {
    fail("accepted a wrong count: " + joined(w));
    return;
  }
  auto num = [&](size_t k) { return std::strtod(v[k].c_str(), nullptr); };
  const double expect[7] = {
      num(0), num(1), num(2), num(3), num(4), num(5), num(v.size() == 8 ? 7 : 5)};
  const double got[7] = {modulus ? p.modulus : p.kn,
                         modulus ? p.kratio : p.ks,
                         p.zeta_n,
                         p.zeta_s,
                         p.mu,
                         p.cohesion,
                         p.tension};
  for (int k = 0; k < 7; ++k)
    if (got[k] != expect[k]) fail("value differs from the words: " + joined(w));
  if (v.size() == 8 && v[6] != "tension")
    fail("accepted without the tension keyword: " + joined(w));
  for (size_t k = 0; k < v.size(); ++k)
    if (!(v.size() == 8 && k == 6))
      for (const char *bad : {"inf", "nan", "x", ","})
        if (v[k].find(bad) != std::string::npos) fail("accepted a non-number: " + joined(w));
  // mixing keeps coefficients in range and symmetric; a material with itself is unchanged
  std::vector<std::string> ref = {"2e9", "1e9", "0.1", "0.2", "0.5", "1e5"};
  if (modulus) ref.insert(ref.begin(), "modulus");
  ContactParams q;
  if (parse_coefficients(ref, q) != "") fail("reference");
  if (!is_mixable(p, q)) fail("materials of the same form not mixable: " + joined(w));
  const ContactParams m = mix(p, q), n = mix(q, p), s = mix(p, p);
  if (!in_range(m)) fail("mix out of range: " + joined(w));
  auto all = [](const ContactParams &c) {
    return std::vector<double>{c.kn,       c.ks,      c.zeta_n,  c.zeta_s, c.mu,
                               c.cohesion, c.tension, c.modulus, c.kratio};
  };
  if (all(m) != all(n)) fail("mix not symmetric: " + joined(w));
  const auto self = all(s), own = all(p);
  for (size_t k = 0; k < own.size(); ++k)
    if (std::fabs(self[k] - own[k]) > 1e-15 * std::fabs(own[k]))
      fail("a material mixed with itself changes: " + joined(w));
}

void check_file()
{
  std::uniform_int_distribution<int> lines(0, 8), kind(0, 9);
  static const char *const names[] = {"rock", "sand", "clay", "a#b", "rock"};
  std::string content;
  for (int l = lines(rng); l > 0; --l) {
    const int k = kind(rng);
    if (k == 0)
      content += "# a comment\n";
    else if (k == 1)
      content += "\n";
    else if (k == 2)
      content += "   \t  \r\n";
    else {
      std::string line = names[std::uniform_int_distribution<int>(0, 4)(rng)];
      line += " ";
      line += names[std::uniform_int_distribution<int>(0, 4)(rng)];
      for (const auto &x : random_words()) line += " " + x;
      if (k == 3) line += " # trailing comment";
      content += line + (k == 4 ? "\r\n" : "\n");
    }
  }
  MaterialTable table;
  const std::string why = read_material_lines(content, table);
  if (!why.empty()) {
    if (why.compare(0, 5, "line ") != 0) fail("refusal without a line number: " + why);
    return;
  }
  for (const auto &entry : table) {
    if (!in_range(entry.second)) fail("file entry out of range");
    auto other = table.find({entry.first.second, entry.first.first});
    if (other == table.end()) fail("file entry without its mirror");
  }
}

}    // namespace

int main(int argc, char **argv)
{
  long executions = 1000000;
  unsigned long seed = 1;
  for (int k = 1; k + 1 < argc; k += 2) {
    if (!std::strcmp(argv[k], "--executions")) executions = std::atol(argv[k + 1]);
    if (!std::strcmp(argv[k], "--seed")) seed = std::strtoul(argv[k + 1], nullptr, 10);
  }
  rng.seed(seed);
  long accepted = 0, files = 0;
  for (long n = 0; n < executions; ++n) {
    const auto w = random_words();
    ContactParams p;
    if (parse_coefficients(w, p).empty()) ++accepted;
    check_words(w);
    if (n % 4 == 0) {
      check_file();
      ++files;
    }
  }
  std::printf("fuzz_coefficients: seed %lu, %ld word lists (%ld accepted), %ld files, %d "
              "failures\n",
              seed, executions, accepted, files, failures);
  return failures ? 1 : 0;
}
