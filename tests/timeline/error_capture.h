#pragma once
// The message of the InputError `run` throws, or "(no error)": tests compare whole messages.
#include <functional>
#include <string>

#include "core/errors.h"

namespace fracaleido::timeline::testing {

inline std::string errorOf(const std::function<void()>& run) {
  try {
    run();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace fracaleido::timeline::testing
