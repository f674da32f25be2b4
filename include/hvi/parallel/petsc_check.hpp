#pragma once
// PetscCall for code that is not itself a PETSc function: a PETSc error becomes a C++ exception
// (docs/design.md "Code style": every PETSc call is checked).
#include <petscsys.h>

#include <stdexcept>
#include <string>

namespace hvi::parallel {

inline void petsc_check(PetscErrorCode code, const char* what) {
  if (code != 0) throw std::runtime_error(std::string("PETSc error ") + std::to_string(code) + " in " + what);
}

}  // namespace hvi::parallel

#define HVI_PETSC(call) ::hvi::parallel::petsc_check((call), #call)
