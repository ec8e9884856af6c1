// pair_style gran/plane/history: the rows of the stable timestep estimate (stable_timestep.h),
// filled contact by contact on reporting steps and summed over ranks by the reverse
// communication, with the per-atom contact counts of damage.

#include "pair_gran_plane_history.h"

#include "stable_timestep.h"

#include "atom.h"

#include <algorithm>

using namespace LAMMPS_NS;
namespace pd = planedem;

// Contact (i, j)'s rows of the assembly's matrices, stiffened to the overlap its relative speed
// carries it to; `ptype` the type pair's kernel coefficients. Out of line, so that the per-step
// loop stays as compact as without it.
[[gnu::noinline]] void PairGranPlaneHistory::add_timestep_rows(int i, int j, double nx, double ny,
                                                               double delta,
                                                               const pd::ContactParams &ptype,
                                                               const pd::ContactResult &res,
                                                               bool owns_j)
{
  const double *rmass = atom->rmass, *radius = atom->radius;
  double **v = atom->v;
  const pd::ContactParams p = pd::at_radii(ptype, radius[i], radius[j]);
  pd::ContactModes modes =
      pd::contact_modes(p, res, rmass[i], rmass[j], radius[i], radius[j], delta, nx, ny);
  const double vn = (v[j][0] - v[i][0]) * nx + (v[j][1] - v[i][1]) * ny;
  pd::stiffen_to_reach(modes, p.kn, (radius[i] + radius[j]) / (radius[i] * radius[j]), delta, vn,
                       std::min(radius[i], radius[j]));
  pd::add_contact(modes, &stab_rows[i * pd::disc_rows_size],
                  owns_j ? &stab_rows[j * pd::disc_rows_size] : nullptr);
}

int PairGranPlaneHistory::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    if (reverse_rows)
      for (int k = 0; k < pd::disc_rows_size; ++k) buf[m++] = stab_rows[i * pd::disc_rows_size + k];
    buf[m++] = contact_count[i];
  }
  return m;
}

void PairGranPlaneHistory::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int j = list[k];
    if (reverse_rows)
      for (int c = 0; c < pd::disc_rows_size; ++c)
        stab_rows[j * pd::disc_rows_size + c] += buf[m++];
    contact_count[j] += buf[m++];
  }
}
