#pragma once
// Tests that a page of docs/ holds a table the code makes (operators, AOVs), so a changed
// table cannot leave the documentation behind.
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

namespace fracaleido::testing {

// `table` stands in docs/`page` as a paragraph of its own; on failure the message shows the
// table to paste, made by `maker`.
inline ::testing::AssertionResult docsHoldTable(const std::string& page, const std::string& table,
                                                const std::string& maker) {
  std::ifstream file(std::string(FRACALEIDO_SOURCE_DIR) + "/docs/" + page);
  if (!file) return ::testing::AssertionFailure() << "cannot read docs/" << page;
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (text.find("\n\n" + table + "\n") != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "docs/" << page << " should hold this table (made by " << maker << "):\n"
                                       << table;
}

}  // namespace fracaleido::testing
