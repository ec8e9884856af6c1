// pair_style gran/plane/history damage yes: per-atom damage in custom properties (fix
// property/atom), so that dumps can name them (d_damage), and they migrate with the atoms and go
// into restart files.

#include "pair_gran_plane_history.h"

#include "atom.h"
#include "error.h"
#include "fix.h"
#include "modify.h"

#include <algorithm>

using namespace LAMMPS_NS;

void PairGranPlaneHistory::ensure_damage_properties()
{
  int flag, cols;
  if (atom->find_custom("damage", flag, cols) < 0) {
    Fix *fix = modify->add_fix("PLANEDEM_DAMAGE all property/atom d_damage d_bonds_max ghost no");
    // data files carry the damage in the contacts file (write_contacts_file): a section of
    // their own would need read_data ... fix PLANEDEM_DAMAGE NULL PLANEDEM_DAMAGE to be read
    fix->wd_section = 0;
  }
}

void PairGranPlaneHistory::find_damage_properties()
{
  index_damage = index_bonds_max = -1;
  if (!damage) return;
  ensure_damage_properties();    // e.g. after read_restart
  int flag, cols;
  index_damage = atom->find_custom("damage", flag, cols);
  const bool ok1 = index_damage >= 0 && flag == 1 && cols == 0;
  index_bonds_max = atom->find_custom("bonds_max", flag, cols);
  const bool ok2 = index_bonds_max >= 0 && flag == 1 && cols == 0;
  if (!ok1 || !ok2)
    error->all(FLERR, "Pair style {} damage yes needs per-atom doubles d_damage and d_bonds_max",
               STYLE);
}

// damage = 1 - (contacts now) / (most contacts the atom ever had): 0 intact, 1 detached
void PairGranPlaneHistory::update_damage()
{
  double *dmg = atom->dvector[index_damage];
  double *most = atom->dvector[index_bonds_max];
  for (int i = 0; i < atom->nlocal; ++i) {
    most[i] = std::max(most[i], contact_count[i]);
    dmg[i] = most[i] > 0.0 ? 1.0 - contact_count[i] / most[i] : 0.0;
  }
}
