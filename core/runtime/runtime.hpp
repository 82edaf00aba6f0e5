#pragma once
// MPI and PETSc start-up and shut-down in one object: construct it first in main, and everything
// after it may use MPI and PETSc; its destructor finalises both, also when an exception unwinds.
#include <mpi.h>

#include <string>
#include <vector>

namespace shapeflow {

class Runtime {
 public:
  // petsc_arguments are passed to PETSc's options database (e.g. "-ksp_type", "cg").
  explicit Runtime(const std::vector<std::string>& petsc_arguments = {});
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  static int rank(MPI_Comm comm = MPI_COMM_WORLD);
  static int size(MPI_Comm comm = MPI_COMM_WORLD);
};

}  // namespace shapeflow
