#include "preview/preview_document.h"

#include <algorithm>

#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "output/atomic_file.h"
#include "timeline/text_edit.h"

namespace fracaleido::preview {

PreviewDocument::PreviewDocument(std::filesystem::path file) : file_(std::move(file)) { reload(); }

namespace {

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

void PreviewDocument::reload() {
  try {
    text_ = readFile(file_);
    timeline::Timeline loaded = timeline::parseTimeline(text_, file_.string(), overrides_);
    timeline::validateTimeline(loaded);  // a value bad at some frame is the file's error now, not an override's later
    timeline_ = std::move(loaded);
    error_.clear();
  } catch (const InputError& e) {
    error_ = e.what();
  } catch (const UsageError& e) {
    error_ = e.what();
  }
  ++generation_;
}

void PreviewDocument::setOverride(const std::string& path, const std::optional<std::string>& value) {
  setOverrides({{path, value}});
}

void PreviewDocument::setOverrides(const std::vector<std::pair<std::string, std::optional<std::string>>>& values) {
  std::vector<timeline::Override> next = overrides_;
  for (const auto& change : values) {
    const std::string& path = change.first;  // not a structured binding: clang 14's lambdas cannot capture one
    next.erase(std::remove_if(next.begin(), next.end(), [&](const timeline::Override& o) { return o.path == path; }),
               next.end());
    if (change.second) next.push_back({path, *change.second, ""});
  }
  timeline::Timeline loaded = timeline::parseTimeline(text_, file_.string(), next);  // throws: nothing changes
  timeline::validateTimeline(loaded);
  overrides_ = std::move(next);
  timeline_ = std::move(loaded);
  error_.clear();
  ++generation_;
}

void PreviewDocument::replaceFile(const std::string& edited, const std::vector<timeline::Override>& remaining) {
  if (readFile(file_) != text_) {
    reload();
    throw Conflict("'" + file_.string() + "' changed on disk since the page read it: read again, nothing written");
  }
  // The edited file must mean what the preview shows: the same values at every frame.
  const timeline::Timeline written = timeline::parseTimeline(edited, file_.string(), remaining);
  for (const int frame : {0, timeline::frameCount(*timeline_) / 2, timeline::frameCount(*timeline_) - 1}) {
    const double t = timeline::frameTime(*timeline_, frame);
    if (timeline::evaluatedJson(written, t) != timeline::evaluatedJson(*timeline_, t))
      throw Failure("the edited file would not give the preview's values at frame " + std::to_string(frame) +
                    ": nothing written (please report this as a bug)");
  }
  output::writeTextFileAtomically(file_, edited);
  overrides_ = remaining;
  reload();
}

void PreviewDocument::writeOverridesToFile() {
  if (!timeline_) throw Conflict("the file does not read: fix it first");
  if (overrides_.empty()) return;
  replaceFile(timeline::writeOverrides(text_, overrides_, file_.string()), {});
}

void PreviewDocument::addKeyToFile(const std::string& path, double timeSeconds, const std::string& value,
                                   bool makeTrack) {
  if (!timeline_) throw Conflict("the file does not read: fix it first");
  std::vector<timeline::Override> remaining;
  for (const timeline::Override& o : overrides_)
    if (o.path != path) remaining.push_back(o);
  const std::string edited = timeline::addKeyframe(text_, path, timeSeconds, value, makeTrack, file_.string());
  // The preview shows the timeline with the key, whose values the check compares against; on
  // any refusal but a file changed on disk (which reloads it) the timeline stays as it was.
  // (Moving from an optional leaves it engaged, holding a moved-from timeline: hence the reset.)
  std::optional<timeline::Timeline> before = std::move(timeline_);
  timeline_.reset();
  try {
    timeline_ = timeline::parseTimeline(edited, file_.string(), remaining);
    replaceFile(edited, remaining);
  } catch (const Conflict&) {
    throw;
  } catch (...) {
    timeline_ = std::move(before);
    throw;
  }
}

void PreviewDocument::clearOverrides() {
  overrides_.clear();
  reload();
}

}  // namespace fracaleido::preview
