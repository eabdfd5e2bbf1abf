// launcher.cpp - the body of `demcontact-lammps`: LAMMPS's own main (same
// command line as `lmp`, also under mpirun) with `pair_style demcontact`
// registered before the input is read.

#include "exceptions.h"
#include "input.h"
#include "lammps.h"

#include <mpi.h>

#include <cstdio>

using namespace LAMMPS_NS;

extern "C" int demcontact_lammps_register_impl(void *handle, char *why, size_t n);

extern "C" int demcontact_lammps_main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  MPI_Comm comm = MPI_COMM_WORLD;
  try {
    LAMMPS *lmp = new LAMMPS(argc, argv, comm);
    char why[512];
    if (demcontact_lammps_register_impl(lmp, why, sizeof(why)) != 0) {
      std::fprintf(stderr, "ERROR: %s\n", why);
      delete lmp;
      MPI_Abort(comm, 1);
    }
    lmp->input->file();
    delete lmp;
  } catch (LAMMPSAbortException &ae) {
    MPI_Abort(ae.universe, 1);
  } catch (LAMMPSException &) {
    MPI_Barrier(comm);
    MPI_Finalize();
    return 1;
  }
  MPI_Barrier(comm);
  MPI_Finalize();
  return 0;
}
