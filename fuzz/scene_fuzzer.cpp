// libFuzzer target over the scene-file parser: any bytes, as a scene file and
// with an override, must give a scene or errors; never a crash, a hang or
// undefined behaviour. A scene that parses must survive a save/load round trip.
#include "lightlab/scene_json.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const lightlab::SceneParseResult parsed = lightlab::parseScene(text, "fuzz.json");
  if (parsed.ok()) {
    const lightlab::SceneParseResult again = lightlab::parseScene(lightlab::sceneToJson(*parsed.scene), "saved.json");
    if (!again.ok() || !(*again.scene == *parsed.scene)) {
      std::abort();  // what we save must load back as the same scene
    }
  } else if (parsed.errors.empty()) {
    std::abort();  // a rejected file must say why
  }
  // The same bytes as a --set value exercise the override path.
  const auto override = lightlab::parseOverride(text);
  if (override) {
    (void)lightlab::parseScene("{}", "fuzz-set", {*override});
  }
  return 0;
}
