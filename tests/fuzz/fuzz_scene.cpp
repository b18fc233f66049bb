// libFuzzer target: the scene reader (TOML → Scene, every key validated). Any input must give a
// Scene or an InputError with a message; anything else (a crash, a sanitizer report, another
// exception) is a bug. Crashes found become files in tests/regression/scene/ (replayed by
// tests/unit/fuzz_regression_test.cpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "brash/app/errors.h"
#include "brash/app/scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)brash::app::read_scene_text(text, "fuzz.toml", {});
  } catch (const brash::app::InputError&) {
  }
  return 0;
}
