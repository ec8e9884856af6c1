// The coefficients of the plane contact law for one pair of element types, and the feature set
// a kernel is compiled with: which coefficients need which feature is decided here, once.
#pragma once

#include <type_traits>

namespace planedem {

// Material parameters of one pair of element types (2D: per unit thickness).
struct ContactParams {
  double kn = 0.0;          // normal stiffness per unit area (pressure / length)
  double ks = 0.0;          // tangential stiffness per unit area
  double zeta_n = 0.0;      // normal damping ratio (paper's zeta_n)
  double zeta_s = 0.0;      // tangential damping ratio
  double mu = 0.0;          // friction coefficient
  double cohesion = 0.0;    // shear cohesion |c| >= 0
  double tension = 0.0;     // tensile strength >= 0: region II is f_n >= -tension
  // contacts that cannot hold tension keep their relative turn within the roll window (the
  // paper's rolling moment); false: they restart their plane every step (no rolling moment)
  bool rolling = true;
  // slip plastic with its offset stored as one least-squares quadratic over the region, material
  // joining with it extended (pair_style ... slip quadratic): cheaper, but it ratchets under
  // cyclic loads (docs/model.md); false: the exact piecewise offset, material joining unstrained
  bool slip_quadratic = false;
  // the resultants of contacts that can bond are the virtual work of their distributed forces
  // on the paper's displacements (the derivatives of the stored energy: pair_style ... moment
  // work), and dropping the common turn keeps their normal displacement; false: the paper's
  // F_n, F_s, M and torques (docs/model.md, "Energy under rotation")
  bool moment_work = false;
  // The modulus form (size-independent material): where modulus > 0, each contact takes
  // kn = modulus / (r_i + r_j) from its own radii and ks = kn / kratio (at_radii()); kn and ks
  // above are then unused.
  double modulus = 0.0;    // E* (pressure)
  double kratio = 0.0;     // kn / ks (> 0)
};

// The coefficients of one contact: those of its type pair, with the modulus form resolved for
// its radii (docs/model.md: kn = E* / (r_i + r_j), so that the bond stiffness kn b and the
// strength do not depend on the size of the elements).
inline ContactParams at_radii(const ContactParams &p, double ri, double rj)
{
  ContactParams q = p;
  if (p.modulus > 0.0) {
    q.kn = p.modulus / (ri + rj);
    q.ks = p.kratio > 0.0 ? q.kn / p.kratio : 0.0;
  }
  return q;
}

// The same, without a copy where the type pair's coefficients serve as they are: `scratch`
// holds the resolved ones of the modulus form.
inline const ContactParams &at_radii(const ContactParams &p, double ri, double rj,
                                     ContactParams &scratch)
{
  if (!(p.modulus > 0.0)) return p;
  scratch = at_radii(p, ri, rj);
  return scratch;
}

// Compile-time feature set: a switched-off feature costs nothing.
template <bool Damping, bool Cohesion, bool Tangential, bool Plastic> struct Features {
  static constexpr bool damping = Damping;
  static constexpr bool cohesion = Cohesion;
  static constexpr bool tangential = Tangential;
  static constexpr bool plastic = Plastic;
  static constexpr bool moments = false;    // int f_s x dx too (moment work): WithMoments
};

// The same features with the tangential integrals' moment int f_s x dx, which moment work's
// resultants take (virtual_work.h): a path of its own, so that the others do not pay for it.
template <class F> struct WithMoments : F {
  static constexpr bool moments = true;
};

// A feature set chosen at run time.
struct FeatureSet {
  bool damping = true, cohesion = true, tangential = true, plastic = true;
};

// The features a type pair's coefficients use: dashpots where a damping ratio is nonzero,
// cohesion where c or T is, the tangential part where ks (or the modulus form's kn / ks) is.
// A feature that no coefficient uses gives the same law compiled out (its terms vanish).
inline FeatureSet features_used(const ContactParams &p)
{
  FeatureSet f;
  f.damping = p.zeta_n > 0.0 || p.zeta_s > 0.0;
  f.cohesion = p.cohesion > 0.0 || p.tension > 0.0;
  f.tangential = p.ks > 0.0 || (p.modulus > 0.0 && p.kratio > 0.0);
  return f;
}

// The coefficients a kernel with the features `run` takes: a feature switched off is the same
// law as its coefficients at zero, which lets a kernel that compiles it in run without it.
inline ContactParams kernel_coefficients(const ContactParams &p, const FeatureSet &run)
{
  ContactParams q = p;
  if (!run.tangential) q.ks = q.kratio = 0.0;
  if (!run.cohesion) q.cohesion = q.tension = 0.0;
  if (!run.damping) q.zeta_n = q.zeta_s = 0.0;
  return q;
}

// A pair of this type pair can hold tension: it bonds where its region is not empty.
inline bool can_bond(const ContactParams &p)
{
  return p.tension > 0.0;
}

// Calls fn(Features<...>{}) with the compile-time feature set of `f`: every kernel is
// instantiated once, and the choice is made once per call, not per contact.
template <class Fn> inline void with_features(const FeatureSet &f, Fn &&fn)
{
  auto slip = [&](auto d, auto c, auto t) {
    if (f.plastic)
      fn(Features<decltype(d)::value, decltype(c)::value, decltype(t)::value, true>{});
    else
      fn(Features<decltype(d)::value, decltype(c)::value, decltype(t)::value, false>{});
  };
  auto tangential = [&](auto d, auto c) {
    if (f.tangential)
      slip(d, c, std::true_type{});
    else
      slip(d, c, std::false_type{});
  };
  auto cohesion = [&](auto d) {
    if (f.cohesion)
      tangential(d, std::true_type{});
    else
      tangential(d, std::false_type{});
  };
  if (f.damping)
    cohesion(std::true_type{});
  else
    cohesion(std::false_type{});
}

}    // namespace planedem
