#include "preview/preview_document.h"

#include <algorithm>

#include "core/errors.h"

namespace fracaleido::preview {

PreviewDocument::PreviewDocument(std::filesystem::path file) : file_(std::move(file)) { reload(); }

void PreviewDocument::reload() {
  try {
    timeline_ = timeline::loadTimelineFile(file_, overrides_);
    error_.clear();
  } catch (const InputError& e) {
    error_ = e.what();
  } catch (const UsageError& e) {
    error_ = e.what();
  }
  ++generation_;
}

void PreviewDocument::setOverride(const std::string& path, const std::optional<std::string>& value) {
  std::vector<timeline::Override> next = overrides_;
  next.erase(std::remove_if(next.begin(), next.end(), [&](const timeline::Override& o) { return o.path == path; }),
             next.end());
  if (value) next.push_back({path, *value, ""});
  timeline::Timeline loaded = timeline::loadTimelineFile(file_, next);  // throws: nothing changes
  timeline::validateTimeline(loaded);
  overrides_ = std::move(next);
  timeline_ = std::move(loaded);
  error_.clear();
  ++generation_;
}

void PreviewDocument::clearOverrides() {
  overrides_.clear();
  reload();
}

}  // namespace fracaleido::preview
