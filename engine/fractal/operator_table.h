#pragma once
// The operator table of docs/timeline-format.md, made from the descriptors (a test holds the
// documentation to it).
#include <string>

namespace fracaleido::fractal {

// A Markdown table: one row per parameter (operator, parameter, type, default, range, meaning).
std::string operatorTableMarkdown();

}  // namespace fracaleido::fractal
