// The FRACALEIDO_INJECT_FAULT values (no device needed).
#include <gtest/gtest.h>

#include "core/errors.h"
#include "render/fault_injection.h"

namespace fracaleido::render {
namespace {

using Fault = gpu::Context::Fault;

TEST(FaultInjection, ParsesEachKind) {
  const InjectedFault lost = parseInjectedFault("device_lost@frame:3");
  EXPECT_EQ(lost.fault, Fault::DeviceLostAtSubmit);
  EXPECT_EQ(lost.frame, 3);
  const InjectedFault memory = parseInjectedFault("out_of_memory@frame:0");
  EXPECT_EQ(memory.fault, Fault::OutOfMemoryAtSubmit);
  EXPECT_EQ(memory.frame, 0);
  const InjectedFault allocation = parseInjectedFault("out_of_memory@allocation");
  EXPECT_EQ(allocation.fault, Fault::OutOfMemoryAtAllocation);
  EXPECT_EQ(allocation.frame, std::nullopt);
}

TEST(FaultInjection, RefusesAnythingElseNamingTheVariable) {
  for (const char* bad :
       {"", "device_lost", "device_lost@3", "device_lost@frame:", "device_lost@frame:-1", "device_lost@frame:3x",
        "device_lost@allocation", "lost@frame:3", "out_of_memory@frame:1.5"}) {
    try {
      parseInjectedFault(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const UsageError& error) {
      EXPECT_EQ(std::string(error.what()),
                std::string("fracaleido: error: FRACALEIDO_INJECT_FAULT: expected device_lost@frame:N, "
                            "out_of_memory@frame:N or out_of_memory@allocation, got '") +
                    bad + "'");
    }
  }
}

}  // namespace
}  // namespace fracaleido::render
