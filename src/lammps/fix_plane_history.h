// The per-contact history store of pair_style gran/plane/history: LAMMPS's FixNeighHistory, with
// its restart written from what is current.
//
// Between runs the per-atom partner lists hold the history (post_run() copied the neighbor list's
// values into them). write_restart (without noinit) then moves atoms to their processors and
// rebuilds the ghosts, without a new neighbor list, and FixNeighHistory::write_restart() copies the
// now stale list into the partner lists again: pairs get each other's histories (on one rank as
// on several, wherever an atom was outside the box or its subdomain). This class copies the list
// only while it is current (during a run or a minimization: a periodic restart). Its style is
// NEIGH_HISTORY, so that restart files read and write as FixNeighHistory's.
#pragma once

#include "fix_neigh_history.h"
#include "modify.h"

namespace LAMMPS_NS {

class FixPlaneHistory : public FixNeighHistory {
 public:
  FixPlaneHistory(class LAMMPS *, int, char **);
  void post_neighbor() override;
  void post_run() override;
  void write_restart(FILE *) override;
  void unpack_restart(int, int) override;

  // A step of a run or a minimization updates the histories in the neighbor list (the pair
  // style says so at every step: a run with pre no has no setup that would)
  void steps_update_the_list() { partners_current = false; }

 private:
  // the partner lists hold every history (no neighbor list holds a newer one): after post_run(),
  // or before the first list (read_restart, a contacts file)
  bool partners_current = true;
};

// While one lives, fix style NEIGH_HISTORY makes a FixPlaneHistory in this LAMMPS instance: the
// pair style makes its history fix under FixNeighHistory's style name, which restart files
// find it by, and other styles keep LAMMPS's class.
class PlaneHistoryStyle {
 public:
  explicit PlaneHistoryStyle(class Modify *modify);
  ~PlaneHistoryStyle();
  PlaneHistoryStyle(const PlaneHistoryStyle &) = delete;
  PlaneHistoryStyle &operator=(const PlaneHistoryStyle &) = delete;

 private:
  class Modify *modify;
  Modify::FixCreator saved = nullptr;    // the creator it replaced, or none
};

}    // namespace LAMMPS_NS
