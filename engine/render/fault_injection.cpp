#include "render/fault_injection.h"

#include <charconv>
#include <cstdlib>

#include "core/errors.h"

namespace fracaleido::render {

InjectedFault parseInjectedFault(const std::string& text) {
  const auto fail = [&]() -> InjectedFault {
    throw UsageError(
        "FRACALEIDO_INJECT_FAULT",
        "expected device_lost@frame:N, out_of_memory@frame:N or out_of_memory@allocation, got '" + text + "'");
  };
  const size_t at = text.find('@');
  if (at == std::string::npos) return fail();
  const std::string kind = text.substr(0, at), when = text.substr(at + 1);
  if (kind == "out_of_memory" && when == "allocation") return {gpu::Context::Fault::OutOfMemoryAtAllocation, {}};
  InjectedFault injected;
  if (kind == "device_lost")
    injected.fault = gpu::Context::Fault::DeviceLostAtSubmit;
  else if (kind == "out_of_memory")
    injected.fault = gpu::Context::Fault::OutOfMemoryAtSubmit;
  else
    return fail();
  constexpr std::string_view kFrame = "frame:";
  if (!when.starts_with(kFrame)) return fail();
  int frame = -1;
  const char* begin = when.data() + kFrame.size();
  const char* end = when.data() + when.size();
  const auto [stop, ec] = std::from_chars(begin, end, frame);
  if (ec != std::errc() || stop != end || frame < 0) return fail();
  injected.frame = frame;
  return injected;
}

std::optional<InjectedFault> injectedFaultFromEnvironment() {
  const char* value = std::getenv("FRACALEIDO_INJECT_FAULT");
  if (value == nullptr || *value == '\0') return std::nullopt;
  return parseInjectedFault(value);
}

}  // namespace fracaleido::render
