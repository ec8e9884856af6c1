// A LAMMPS instance driven through its library interface with the planedem plugin loaded.
// One instance at a time per process: LAMMPS keeps its plugin list process-wide, and deleting
// the instance unloads the plugin, so the next instance loads it afresh.
#pragma once

#include "atom.h"
#include "domain.h"
#include "exceptions.h"
#include "input.h"
#include "lammps.h"
#include "library.h"
#include "lmptype.h"
#include "modify.h"

#include <mpi.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

struct LammpsSession {
  std::unique_ptr<LAMMPS_NS::LAMMPS> lmp;
  std::string logfile;

  explicit LammpsSession(const std::string &log = "none")
  {
    logfile = log;
    const char *argv[] = {"planedem-test", "-log", logfile.c_str(), "-screen", "none", "-nocite"};
    lmp = std::make_unique<LAMMPS_NS::LAMMPS>(6, const_cast<char **>(argv), MPI_COMM_WORLD);
    cmd(std::string("plugin load ") + PLANEDEM_PLUGIN_PATH);
  }

  void cmd(const std::string &line) { lmp->input->one(line); }
  void cmds(const std::string &text)
  {
    std::istringstream in(text);
    std::string line, acc;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '&') {
        acc += line.substr(0, line.size() - 1) + " ";
        continue;
      }
      acc += line;
      if (acc.find_first_not_of(" \t") != std::string::npos) cmd(acc);
      acc.clear();
    }
  }
  void file(const std::string &path) { lmp->input->file(path.c_str()); }
  void var(const std::string &name, const std::string &value)
  {
    cmd("variable " + name + " index " + value);
  }
  double equal(const std::string &expr)
  {
    cmd("variable planedem_tmp equal " + expr);
    auto *p = static_cast<double *>(lammps_extract_variable(lmp.get(), "planedem_tmp", nullptr));
    const double v = p ? *p : NAN;
    lammps_free(p);
    return v;
  }
  double compute_vector(const std::string &id, int k)
  {
    auto *p = static_cast<double *>(
        lammps_extract_compute(lmp.get(), id.c_str(), LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR));
    return p ? p[k] : NAN;
  }

  // per-atom values by atom ID (minus id_offset; serial runs): columns x, y, vx, vy, omegaz, fx,
  // fy, tqz
  std::vector<std::vector<double>> atoms(int id_offset = 0) const
  {
    auto *atom = lmp->atom;
    std::vector<std::vector<double>> out(atom->natoms + 1);
    for (int i = 0; i < atom->nlocal; ++i) {
      // unwrapped positions
      const int xbox = (atom->image[i] & IMGMASK) - IMGMAX;
      const int ybox = (atom->image[i] >> IMGBITS & IMGMASK) - IMGMAX;
      const double *L = lmp->domain->prd;
      out[atom->tag[i] - id_offset] = {atom->x[i][0] + xbox * L[0],
                                       atom->x[i][1] + ybox * L[1],
                                       atom->v[i][0],
                                       atom->v[i][1],
                                       atom->omega[i][2],
                                       atom->f[i][0],
                                       atom->f[i][1],
                                       atom->torque[i][2]};
    }
    return out;
  }
};

// The message of the LAMMPS error that f ends in, or "" when it runs through.
template <class Fn> std::string error_from(Fn &&f)
{
  try {
    f();
  } catch (LAMMPS_NS::LAMMPSException &e) {
    return e.what();
  }
  return "";
}

inline std::string read_text(const std::string &path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_text(const std::string &path, const std::string &text)
{
  std::ofstream(path) << text;
}

// largest |a - b| over the given column range, scaled by `scale`
inline double max_diff(const std::vector<std::vector<double>> &a,
                       const std::vector<std::vector<double>> &b, int c0, int c1, double scale)
{
  double m = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    for (int c = c0; c < c1 && c < (int)a[i].size(); ++c)
      m = std::max(m, std::fabs(a[i][c] - b[i][c]) / scale);
  return m;
}
