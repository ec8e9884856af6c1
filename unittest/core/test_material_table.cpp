// The coefficients from words (material_table.h): the numbers LAMMPS accepts, both coefficient
// forms and the tension's default, what is refused and why, the mixing rule against its closed
// forms, and the table of a material file (both orders, comments, the line of an error).
#include "material_table.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace planedem;

namespace {

std::vector<std::string> words(const std::string &line)
{
  std::vector<std::string> out;
  std::string w;
  for (char c : line + " ") {
    if (c == ' ') {
      if (!w.empty()) out.push_back(w);
      w.clear();
    } else {
      w += c;
    }
  }
  return out;
}

bool has(const std::string &text, const std::string &part)
{
  return text.find(part) != std::string::npos;
}

}    // namespace

TEST(MaterialTable, DecimalsAsLammpsTakesThem)
{
  for (const char *w : {"1", "-2.5", "+.5", "3.", "1e10", "1.E-3", "007", "0.0e+00"})
    EXPECT_TRUE(is_decimal(w)) << w;
  for (const char *w :
       {"", "e5", ".", "-", "1e", "1e+", "inf", "nan", "0x10", "1.0.0", " 1", "1 ", "1,5", "--1"})
    EXPECT_FALSE(is_decimal(w)) << "'" << w << "'";
}

TEST(MaterialTable, BothFormsAndTheTensionDefault)
{
  ContactParams p;
  ASSERT_EQ(parse_coefficients(words("1e10 5e9 0.1 0.2 0.5 1e5"), p), "");
  EXPECT_EQ(p.kn, 1e10);
  EXPECT_EQ(p.ks, 5e9);
  EXPECT_EQ(p.zeta_n, 0.1);
  EXPECT_EQ(p.zeta_s, 0.2);
  EXPECT_EQ(p.mu, 0.5);
  EXPECT_EQ(p.cohesion, 1e5);
  EXPECT_EQ(p.tension, 1e5);    // T defaults to c
  EXPECT_EQ(p.modulus, 0.0);
  ASSERT_EQ(parse_coefficients(words("1e10 5e9 0.1 0.2 0.5 1e5 tension 2e6"), p), "");
  EXPECT_EQ(p.tension, 2e6);
  ASSERT_EQ(parse_coefficients(words("modulus 2e8 2.5 0.1 0.1 0.5 0"), p), "");
  EXPECT_EQ(p.modulus, 2e8);
  EXPECT_EQ(p.kratio, 2.5);
  EXPECT_EQ(p.kn, 0.0);
  EXPECT_EQ(p.ks, 0.0);
  EXPECT_EQ(p.tension, 0.0);
  // the fixed order of restart files
  double v[coefficient_count];
  p.kn = 1.0, p.ks = 2.0, p.zeta_n = 3.0, p.zeta_s = 4.0, p.mu = 5.0, p.cohesion = 6.0;
  p.tension = 7.0, p.modulus = 8.0, p.kratio = 9.0;
  to_array(p, v);
  for (int k = 0; k < coefficient_count; ++k) EXPECT_EQ(v[k], k + 1.0);
  const ContactParams q = from_array(v);
  EXPECT_EQ(q.kratio, 9.0);
  EXPECT_EQ(q.cohesion, 6.0);
}

TEST(MaterialTable, WhatIsRefusedSaysWhy)
{
  const ContactParams untouched;
  struct Case {
    const char *line, *why;
  };
  for (const Case &c : {Case{"1e10 5e9 0.1 0.2 0.5", "found 5 values"},
                        Case{"1e10 5e9 0.1 0.2 0.5 1e5 7", "found 7 values"},
                        Case{"1e10 -5e9 0.1 0.2 0.5 1e5", "ks must be a finite number >= 0"},
                        Case{"1e10 5e9 x 0.2 0.5 1e5", "zeta_n is not a number: x"},
                        Case{"1e101 5e9 0.1 0.2 0.5 1e5", "out of range"},
                        Case{"0 5e9 0.1 0.2 0.5 1e5", "kn must be > 0"},
                        Case{"1e10 5e9 0.1 0.2 0.5 1e5 strength 2e6", "unknown keyword strength"},
                        Case{"modulus 2e8 0 0.1 0.1 0.5 0", "kratio must be > 0"},
                        Case{"modulus 2e8 2.5 0.1 0.1 0.5", "expected modulus E kratio"}}) {
    ContactParams p;
    const std::string why = parse_coefficients(words(c.line), p);
    EXPECT_TRUE(has(why, c.why)) << c.line << ": " << why;
    EXPECT_EQ(p.kn, untouched.kn) << c.line;    // set only on success
  }
}

// Springs in series (harmonic means), geometric means of the damping ratios and friction, the
// weaker strength, rolling only where both roll; the modulus form mixes E and the shear
// stiffness E / kratio harmonically; a material mixed with itself is itself.
TEST(MaterialTable, TheMixingRule)
{
  ContactParams a, b;
  a.kn = 1e10, b.kn = 3e10;
  a.ks = 4e9, b.ks = 1e9;
  a.zeta_n = 0.04, b.zeta_n = 0.09;
  a.zeta_s = 0.1, b.zeta_s = 0.4;
  a.mu = 0.25, b.mu = 0.64;
  a.cohesion = 1e5, b.cohesion = 2e5;
  a.tension = 3e6, b.tension = 1e6;
  b.rolling = false;
  const ContactParams m = mix(a, b);
  EXPECT_DOUBLE_EQ(m.kn, 2.0 * 1e10 * 3e10 / 4e10);
  EXPECT_DOUBLE_EQ(m.ks, 2.0 * 4e9 * 1e9 / 5e9);
  EXPECT_DOUBLE_EQ(m.zeta_n, 0.06);
  EXPECT_DOUBLE_EQ(m.zeta_s, 0.2);
  EXPECT_DOUBLE_EQ(m.mu, 0.4);
  EXPECT_EQ(m.cohesion, 1e5);
  EXPECT_EQ(m.tension, 1e6);
  EXPECT_FALSE(m.rolling);
  EXPECT_EQ(m.modulus, 0.0);
  const ContactParams self = mix(a, a);
  EXPECT_EQ(self.kn, a.kn);
  EXPECT_EQ(self.zeta_n, a.zeta_n);
  EXPECT_EQ(self.mu, a.mu);
  ContactParams e, f;
  e.modulus = 2e8, e.kratio = 2.0;    // shear stiffness 1e8
  f.modulus = 6e8, f.kratio = 1.5;    // 4e8
  EXPECT_FALSE(is_mixable(a, e));
  EXPECT_TRUE(is_mixable(e, f));
  const ContactParams g = mix(e, f);
  const double E = 2.0 * 2e8 * 6e8 / 8e8, shear = 2.0 * 1e8 * 4e8 / 5e8;
  EXPECT_DOUBLE_EQ(g.modulus, E);
  EXPECT_DOUBLE_EQ(g.kratio, E / shear);
}

TEST(MaterialTable, AFileGivesBothOrdersAndNamesTheLineOfAnError)
{
  MaterialTable table;
  const std::string file = "# sandstone\n"
                           "grain grain 1e10 5e9 0.1 0.1 0.5 1e5 tension 2e6\n"
                           "\n"
                           "grain cement 2e10 1e10 0.2 0.2 0.4 0    # no bond\n";
  ASSERT_EQ(read_material_lines(file, table), "");
  ASSERT_EQ(table.size(), 3u);
  EXPECT_EQ((table[{"grain", "grain"}].tension), 2e6);
  EXPECT_EQ((table[{"cement", "grain"}].kn), 2e10);
  EXPECT_EQ((table[{"grain", "cement"}].mu), 0.4);
  MaterialTable again;
  const std::string twice = file + "cement grain 2e10 1e10 0.2 0.2 0.4 0\n";
  EXPECT_EQ(read_material_lines(twice, again),
            "line 5: materials cement grain were given already on line 4");
  MaterialTable bad;
  EXPECT_TRUE(has(read_material_lines("grain grain 1e10 5e9 0.1\n", bad), "line 1: "));
  EXPECT_TRUE(has(read_material_lines("\n\ngrain\n", bad), "line 3: expected name_a name_b"));
}
