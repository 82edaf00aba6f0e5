#pragma once
// PETSc objects owned by C++: every PETSc call is checked by PETSC_CHECK, which turns an error
// code into a shapeflow::Error naming the call, the file and the line (PETSc's own message is
// printed by its error handler first); and Vec, Mat, KSP and DM handles are destroyed by RAII.
#include <petscdm.h>
#include <petscksp.h>

#include <string>
#include <utility>

#include "core/error.hpp"

namespace shapeflow {

[[noreturn]] inline void petsc_failed(PetscErrorCode code, const char* call, const char* file,
                                      int line) {
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  throw Error(std::string("PETSc call failed: ") + call + " (" + (text ? text : "unknown error") +
              ") at " + file + ":" + std::to_string(line));
}

#define PETSC_CHECK(...)                                                        \
  do {                                                                          \
    const PetscErrorCode petsc_code_ = (__VA_ARGS__);                           \
    if (PetscUnlikely(petsc_code_))                                             \
      ::shapeflow::petsc_failed(petsc_code_, #__VA_ARGS__, __FILE__, __LINE__); \
  } while (0)

// A PETSc object with its destroy function: move-only, destroyed once.
template <class T, PetscErrorCode (*Destroy)(T*)>
class PetscHandle {
 public:
  PetscHandle() = default;
  explicit PetscHandle(T object) : object_(object) {}
  ~PetscHandle() { reset(); }
  PetscHandle(PetscHandle&& other) noexcept : object_(std::exchange(other.object_, nullptr)) {}
  PetscHandle& operator=(PetscHandle&& other) noexcept {
    if (this != &other) {
      reset();
      object_ = std::exchange(other.object_, nullptr);
    }
    return *this;
  }
  PetscHandle(const PetscHandle&) = delete;
  PetscHandle& operator=(const PetscHandle&) = delete;

  operator T() const { return object_; }
  T get() const { return object_; }
  T* out() {  // for the PETSc calls that create the object
    reset();
    return &object_;
  }
  void reset() {
    if (object_) Destroy(&object_);
    object_ = nullptr;
  }

 private:
  T object_ = nullptr;
};

using PetscVecHandle = PetscHandle<Vec, VecDestroy>;
using PetscMatHandle = PetscHandle<Mat, MatDestroy>;
using PetscKspHandle = PetscHandle<KSP, KSPDestroy>;
using PetscDmHandle = PetscHandle<DM, DMDestroy>;

}  // namespace shapeflow
