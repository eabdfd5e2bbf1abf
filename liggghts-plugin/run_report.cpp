/*
 * run_report.cpp - what the demcontact model reports once per run: the
 * contacts whose overlap reached the effective radius R*
 * (cpp/demcontact_validity.hpp), counted by each pair style and wall fix on
 * every rank and warned at the end of the run with the count over all
 * ranks and the largest overlap / R*.
 *
 * LIGGGHTS's granular model interface has no end-of-run call; its fixes do
 * (Fix::post_run, on every rank, after every run). Each model therefore
 * keeps its tally in a fix of style "demcontact/run_report" with an id of
 * its own, created at the model's first init through LIGGGHTS's
 * Modify::add_fix (as LIGGGHTS's own styles create their helper fixes). The
 * style is added to that Modify's table of fix styles, which LIGGGHTS 3.8
 * keeps private: C++ exempts names in an explicit template instantiation
 * from access checking ([temp.explicit]; settings_access.cpp does the same
 * for Settings), which gives a pointer to that member without modifying or
 * re-declaring the LIGGGHTS class. The fix stores nothing in restart files
 * and acts only after a run.
 *
 * Licence: GPL-2.0-or-later, as LIGGGHTS, whose headers this file includes
 * (the liggghts-plugin/ package; the core it calls is MIT OR Apache-2.0).
 */
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "comm.h"
#include "error.h"
#include "fix.h"
#include "modify.h"
#include "normal_model_demcontact.h"

using namespace LAMMPS_NS;

namespace demcontact_liggghts {
namespace {

const char *const STYLE = "demcontact/run_report";

class FixRunReport : public Fix {
 public:
  FixRunReport(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {
    if (narg != 3)
      error->all(FLERR, "fix demcontact/run_report takes no arguments (the demcontact model creates it)");
  }
  int setmask() { return FixConst::POST_RUN; }

  /* One warning per run and model, from the tallies of all ranks. */
  void post_run() {
    unsigned long long mine = deep.count, total = 0;
    double worst_mine = deep.worst_ratio, worst = 0.0;
    MPI_Allreduce(&mine, &total, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, world);
    MPI_Allreduce(&worst_mine, &worst, 1, MPI_DOUBLE, MPI_MAX, world);
    deep.reset();
    if (total == 0 || comm->me != 0) return;
    demcontact::host::DeepOverlaps all;
    all.merge(total, worst);
    error->warning(FLERR, all.message(who).c_str());
  }

  demcontact::host::DeepOverlaps deep;
  std::string who;
};

Fix *create(LAMMPS *lmp, int narg, char **arg) { return new FixRunReport(lmp, narg, arg); }

typedef Fix *(*FixCreatorFn)(LAMMPS *, int, char **);
typedef std::map<std::string, FixCreatorFn> FixMap;

struct FixMapTag {
  typedef FixMap *Modify::*type;
  friend type member_pointer(FixMapTag);
};

template <typename Tag, typename Tag::type Member>
struct ExposeMember {
  friend typename Tag::type member_pointer(Tag) { return Member; }
};

template struct ExposeMember<FixMapTag, &Modify::fix_map>;

}  // namespace

demcontact::host::DeepOverlaps *run_tally(LAMMPS *lmp, const std::string &id, const std::string &who) {
  Modify *modify = lmp->modify;
  int at = modify->find_fix(id.c_str());
  if (at < 0) {
    FixMap *styles = modify->*member_pointer(FixMapTag());
    if (styles->find(STYLE) == styles->end()) (*styles)[STYLE] = &create;
    std::vector<char> a(id.begin(), id.end()), g(4, '\0'), s(STYLE, STYLE + std::strlen(STYLE) + 1);
    a.push_back('\0');
    std::strcpy(&g[0], "all");
    char *args[3] = {&a[0], &g[0], &s[0]};
    modify->add_fix(3, args);
    at = modify->find_fix(id.c_str());
  }
  if (at < 0 || std::strcmp(modify->fix[at]->style, STYLE) != 0) {
    const std::string why =
        who + ": fix id " + id + " is taken by another fix (model demcontact keeps its run report there)";
    lmp->error->all(FLERR, why.c_str());
  }
  FixRunReport *fix = static_cast<FixRunReport *>(modify->fix[at]);
  fix->who = who;
  return &fix->deep;
}

}  // namespace demcontact_liggghts
