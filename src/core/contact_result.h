// What one evaluation of the plane contact law takes of the pair beyond its history, and what it
// gives back.
#pragma once

namespace planedem {

// What changes from step to step for one pair.
struct PairGeometry {
  double ri = 0.0, rj = 0.0;    // radii
  double delta = 0.0;           // approach: ri + rj - centre distance
  double mean_mass = 0.0;       // m of the damping law: mean of the two masses
  double dt = 0.0;              // timestep
  bool energy = true;           // compute the stored energy (LAMMPS: only when eflag asks)
};

enum ContactFlag : int {
  too_deep = 1,           // r'_i or r'_j <= 0: outside the model, nothing computed
  too_wide = 2,           // region reached |x| = min(ri, rj) and was clipped there
  region_overflow = 4,    // the region needed more pieces than it can store
  // overlap beyond the smaller radius: far outside the model (a parabolic gap of small
  // overlaps), where a fast impact would pass the discs through each other
  beyond_validity = 8
};

struct ContactResult {
  double Fn = 0.0, Fs = 0.0, M = 0.0;    // resultants, force of j on i
  double Ti = 0.0, Tj = 0.0;             // torques on i and j about their centres
  double width = 0.0;                    // total width of the contact region
  double damping_width = 0.0;            // b* the dashpots of this step were taken from
  double tension_width = 0.0;            // the part of it where f_n < 0
  double energy = 0.0;                   // elastic energy stored in the contact now
  double dissipated_damping = 0.0;       // dashpot work in this step (>= 0)
  double dissipated_slip = 0.0;          // frictional slip work in this step (>= 0)
  // Normal spring energy that left the contact with the parts of the region dropped in this
  // step (bond breakage, shrinking), minus that of the parts added (which appear with their
  // springs already strained): closes the energy balance of central contacts (docs).
  double released = 0.0;
  // Work the two elements did on the contact over this step, from the resultants at both ends
  // of the step (trapezoid) and the step's increments of delta and of the turns: F_n d(delta)
  // - M (d theta_i - d theta_j) - F_s (r'_i d theta_i + r'_j d theta_j). Kinetic energy plus
  // its sum is conserved; stored energy plus the dissipation counters falls short of it by the
  // work of the model's non-conservative kinematics (the moment of turning contacts). Valid on
  // the first evaluation of a step (re-evaluating starts the trapezoid from itself).
  double work = 0.0;
  double stiff_n = 0.0, stiff_s = 0.0, stiff_r = 0.0;    // kn*b, ks*b, kn*int x^2: timestep
  bool alive = false;     // the contact goes on (region not empty, or overlapping)
  bool broken = false;    // its region emptied now: the last piece torn off by the tensile limit
  int flags = 0;          // ContactFlag bits
};
}    // namespace planedem
