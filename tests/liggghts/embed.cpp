// A program embedding LIGGGHTS as a library (libliggghts) that registers the
// demcontact model through liggghts-plugin/demcontact_liggghts.h and runs a
// deck given on its command line (tests/liggghts_embedding.rs):
//   embed <deck> [liggghts arguments...]
#include <mpi.h>

#include <cstdio>
#include <vector>

#include "demcontact_liggghts.h"
#include "input.h"
#include "lammps.h"

int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: embed <deck> [liggghts arguments]\n");
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  if (!demcontact::liggghts::register_styles()) {
    std::fprintf(stderr, "registration failed\n");
    MPI_Abort(MPI_COMM_WORLD, 3);
  }
  // LIGGGHTS's own options: the program name and the arguments after the deck.
  std::vector<char *> args;
  args.push_back(argv[0]);
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  LAMMPS_NS::LAMMPS *lmp =
      new LAMMPS_NS::LAMMPS(static_cast<int>(args.size()) - 1, args.data(), MPI_COMM_WORLD);
  lmp->input->file(argv[1]);
  delete lmp;
  MPI_Finalize();
  return 0;
}
