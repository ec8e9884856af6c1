// FixPlaneHistory: see fix_plane_history.h.
#include "fix_plane_history.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "modify.h"

#include <cmath>

using namespace LAMMPS_NS;

FixPlaneHistory::FixPlaneHistory(LAMMPS *lmp, int narg, char **arg)
    : FixNeighHistory(lmp, narg, arg)
{
}

void FixPlaneHistory::post_neighbor()
{
  FixNeighHistory::post_neighbor();
  partners_current = false;    // the list holds the history now, and the steps update it there
}

void FixPlaneHistory::post_run()
{
  FixNeighHistory::post_run();
  partners_current = true;
}

void FixPlaneHistory::write_restart(FILE *fp)
{
  if (!partners_current) pre_exchange();    // a periodic restart: the list is current
  if (comm->me == 0) {
    int size = 0;
    fwrite(&size, sizeof(int), 1, fp);
  }
}

// A history read from a restart file holds finite values of at most 1e100 in any units (the
// coefficients' limit): anything else is a corrupt file, which the first step would blame on the
// coefficients or on atoms moved by hand.
void FixPlaneHistory::unpack_restart(int nlocal, int nth)
{
  FixNeighHistory::unpack_restart(nlocal, nth);
  for (int n = 0; n < npartner[nlocal]; ++n)
    for (int k = 0; k < dnum; ++k) {
      const double value = valuepartner[nlocal][dnum * n + k];
      if (!(std::fabs(value) <= 1e100))
        error->one(FLERR,
                   "Pair gran/plane/history: the restart file's contact history of atoms {} and "
                   "{} holds {} (value {} of {}): the file is corrupt; write it again, or start "
                   "from a data file or the input deck",
                   atom->tag[nlocal], partner[nlocal][n], value, k + 1, dnum);
    }
}

static Fix *plane_history_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new FixPlaneHistory(lmp, narg, arg);
}

PlaneHistoryStyle::PlaneHistoryStyle(Modify *modify_) : modify(modify_)
{
  auto &map = *modify->fix_map;
  auto found = map.find("NEIGH_HISTORY");
  if (found != map.end()) saved = found->second;
  map["NEIGH_HISTORY"] = &plane_history_creator;
}

PlaneHistoryStyle::~PlaneHistoryStyle()
{
  auto &map = *modify->fix_map;
  if (saved)
    map["NEIGH_HISTORY"] = saved;
  else
    map.erase("NEIGH_HISTORY");
}
