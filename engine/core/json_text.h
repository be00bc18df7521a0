#pragma once
// JSON text for the few places that write it by hand (`eval`, the sweep manifest): both
// print values in a fixed order and format, which a JSON library would not promise.
#include <string>
#include <string_view>

namespace fracaleido {

// `text` as a JSON string literal: quotes and backslashes escaped, control bytes as \u00XX.
std::string jsonString(std::string_view text);

}  // namespace fracaleido
