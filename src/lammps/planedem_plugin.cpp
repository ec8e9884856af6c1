// Registers the planedem styles with LAMMPS (plugin load planedemplugin.so, or
// LAMMPS_PLUGIN_PATH pointing at its folder).
#include "lammpsplugin.h"
#include "version.h"

#include "pair_gran_plane_history.h"

using namespace LAMMPS_NS;

static Pair *gran_plane_history_creator(LAMMPS *lmp)
{
  return new PairGranPlaneHistory(lmp);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc)regfunc;
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = "pair";
  plugin.name = "gran/plane/history";
  plugin.info = "planedem 0.1: 2D plane contact with cohesion (gran/plane/history)";
  plugin.author = "planedem developers";
  plugin.creator.v1 = (lammpsplugin_factory1 *)&gran_plane_history_creator;
  plugin.handle = handle;
  (*register_plugin)(&plugin, lmp);
}
