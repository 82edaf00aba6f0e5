#pragma once
// One error mechanism for the whole code: exceptions carrying their context, turned into one clear
// message and a non-zero exit at main (cli/main.cpp).
#include <stdexcept>
#include <string>

namespace shapeflow {

// A failure of the run itself (a solver that diverged, a file that could not be written).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input from the user: a case file, a command-line option, a mesh file. Raised before any
// output is written; the message names the file, the line and the key.
class InputError : public Error {
 public:
  using Error::Error;
};

inline void require(bool condition, const std::string& message) {
  if (!condition) throw Error(message);
}

}  // namespace shapeflow
