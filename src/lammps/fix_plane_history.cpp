// FixPlaneHistory: see fix_plane_history.h.
#include "fix_plane_history.h"

#include "comm.h"
#include "modify.h"
#include "utils.h"

using namespace LAMMPS_NS;

FixPlaneHistory::FixPlaneHistory(LAMMPS *lmp, int narg, char **arg)
    : FixNeighHistory(lmp, narg, arg)
{
  // restart files match a fix by ID and style: keep FixNeighHistory's
  delete[] style;
  style = utils::strdup("NEIGH_HISTORY");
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

static Fix *plane_history_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new FixPlaneHistory(lmp, narg, arg);
}

void FixPlaneHistory::register_style(Modify *modify)
{
  (*modify->fix_map)[registered_style] = &plane_history_creator;
}
