#include "core/runtime/runtime.hpp"

#include <petscsys.h>

#include "core/error.hpp"

namespace shapeflow {

Runtime::Runtime(const std::vector<std::string>& petsc_arguments) {
  // PETSc reads its options from argv; the program name comes first.
  std::vector<std::string> storage{"shapeflow"};
  storage.insert(storage.end(), petsc_arguments.begin(), petsc_arguments.end());
  std::vector<char*> pointers;
  for (auto& s : storage) pointers.push_back(s.data());
  pointers.push_back(nullptr);
  int argc = static_cast<int>(storage.size());
  char** argv = pointers.data();
  if (PetscInitialize(&argc, &argv, nullptr, nullptr) != 0)
    throw Error("could not initialise MPI and PETSc");
}

Runtime::~Runtime() {
  PetscFinalize();
}

int Runtime::rank(MPI_Comm comm) {
  int r = 0;
  MPI_Comm_rank(comm, &r);
  return r;
}

int Runtime::size(MPI_Comm comm) {
  int s = 1;
  MPI_Comm_size(comm, &s);
  return s;
}

}  // namespace shapeflow
