// app/allocator.cpp: the settings jemalloc reads at start-up, and what they do to the memory of
// a large allocation. This test links the same file the executable links.
#include <gtest/gtest.h>
#include <jemalloc/jemalloc.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

namespace {

std::string option(const char* name) {
  const char* value = nullptr;
  size_t size = sizeof value;
  if (mallctl(name, &value, &size, nullptr, 0) != 0 || value == nullptr) return "<unreadable>";
  return value;
}

bool readable(const char* path) { return std::ifstream(path).good(); }

// The VmFlags line of the mapping in /proc/self/smaps that holds `address`.
std::string vmFlagsOf(const void* address) {
  const auto target = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t start = 0, end = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> start >> dash >> end && dash == '-' && line.find(':') > line.find(' ')) {
      inside = start <= target && target < end;
      continue;
    }
    if (inside && line.rfind("VmFlags:", 0) == 0) return line;
  }
  return "";
}

TEST(Allocator, ExecutableSettingsReachJemalloc) {
  EXPECT_EQ(option("opt.thp"), "always");
  EXPECT_EQ(option("opt.metadata_thp"), "always");
}

TEST(Allocator, LargeAllocationsAskForHugePages) {
  if (!readable("/proc/self/smaps")) GTEST_SKIP() << "no /proc/self/smaps";
  constexpr size_t kBytes = size_t{64} << 20;
  void* block = std::malloc(kBytes);
  ASSERT_NE(block, nullptr);
  std::memset(block, 1, kBytes);
  const std::string flags = vmFlagsOf(static_cast<char*>(block) + kBytes / 2);
  std::free(block);
  EXPECT_NE(flags.find(" hg"), std::string::npos) << flags;
}

}  // namespace
