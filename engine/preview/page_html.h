#pragma once
// The preview page (page/index.html), embedded at build time: one file, no CDN, no build step.
#include <string_view>

namespace fracaleido::preview {

std::string_view pageHtml();

}  // namespace fracaleido::preview
