#pragma once
// Element access to DMDA vectors as a(i, j, k) in global indices: LocalField scatters a global
// vector into a ghosted local copy (DMGlobalToLocal), OwnedField writes the owned part of a
// global vector in place. Both restore the array when they go out of scope.
#include <petscdmda.h>

#include <array>

#include "core/runtime/petsc_handles.hpp"

namespace shapeflow::flow {

class LocalField {
 public:
  LocalField(DM dm, Vec global) : dm_(dm) {
    PETSC_CHECK(DMGetLocalVector(dm_, &local_));
    PETSC_CHECK(DMGlobalToLocalBegin(dm_, global, INSERT_VALUES, local_));
    PETSC_CHECK(DMGlobalToLocalEnd(dm_, global, INSERT_VALUES, local_));
    PETSC_CHECK(DMDAVecGetArray(dm_, local_, &array_));
  }
  ~LocalField() {
    DMDAVecRestoreArray(dm_, local_, &array_);
    DMRestoreLocalVector(dm_, &local_);
  }
  LocalField(const LocalField&) = delete;
  LocalField& operator=(const LocalField&) = delete;

  double& operator()(int i, int j, int k) { return array_[k][j][i]; }
  double operator()(int i, int j, int k) const { return array_[k][j][i]; }
  double at(const std::array<int, 3>& n) const { return array_[n[2]][n[1]][n[0]]; }

 private:
  DM dm_;
  Vec local_ = nullptr;
  PetscScalar*** array_ = nullptr;
};

class OwnedField {
 public:
  OwnedField(DM dm, Vec global) : dm_(dm), global_(global) {
    PETSC_CHECK(DMDAVecGetArray(dm_, global_, &array_));
  }
  ~OwnedField() { DMDAVecRestoreArray(dm_, global_, &array_); }
  OwnedField(const OwnedField&) = delete;
  OwnedField& operator=(const OwnedField&) = delete;

  double& operator()(int i, int j, int k) { return array_[k][j][i]; }
  double operator()(int i, int j, int k) const { return array_[k][j][i]; }

 private:
  DM dm_;
  Vec global_;
  PetscScalar*** array_ = nullptr;
};

}  // namespace shapeflow::flow
