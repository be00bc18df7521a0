// fracaleido-media.so's one export: the table of its functions (media_api.h).
#include "core/version.h"
#include "output/media_api.h"

namespace {

const fracaleido::output::MediaApi kApi = [] {
  namespace out = fracaleido::output;
  out::MediaApi api;
  api.buildVersion = fracaleido::kVersion;
  api.writeImage = &out::writeImage;
  api.writeDisplayImage = &out::writeDisplayImage;
  api.writeDisplayCodes = &out::writeDisplayCodes;
  api.readImageInfo = &out::readImageInfo;
  api.readSceneLinearImage = &out::readSceneLinearImage;
  api.readDisplayImage = &out::readDisplayImage;
  api.writeContactSheet = &out::writeContactSheet;
  api.openVideoEncoder = &out::openVideoEncoder;
  return api;
}();

}  // namespace

extern "C" __attribute__((visibility("default"))) const fracaleido::output::MediaApi* fracaleido_media_api() {
  return &kApi;
}
