#pragma once
// A test hook, read from the environment in this one place: FRACALEIDO_INJECT_FAULT makes the
// GPU fail on purpose, so the tests can show what a render does when a driver fails for real
// (docs/errors.md). Values:
//   device_lost@frame:N    the first submission of frame N: VK_ERROR_DEVICE_LOST
//   out_of_memory@frame:N  the first submission of frame N: VK_ERROR_OUT_OF_DEVICE_MEMORY
//   out_of_memory@allocation  the renderer's first allocation: VK_ERROR_OUT_OF_DEVICE_MEMORY
#include <optional>
#include <string>

#include "gpu/context.h"

namespace fracaleido::render {

struct InjectedFault {
  gpu::Context::Fault fault = gpu::Context::Fault::DeviceLostAtSubmit;
  std::optional<int> frame;  // the frame whose first submission fails; none: at allocation
};

// Parses a value of FRACALEIDO_INJECT_FAULT; UsageError naming the variable when malformed
// (a mistyped hook must not let a test pass without its fault).
InjectedFault parseInjectedFault(const std::string& text);

// The fault the environment asks for, if any.
std::optional<InjectedFault> injectedFaultFromEnvironment();

}  // namespace fracaleido::render
