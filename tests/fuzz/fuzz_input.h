// Shared by the libFuzzer harnesses (one per loader): the input as text, and as a file for loaders that read
// files. A harness accepts InputError (the promised clear error); anything else, a crash, a hang, a leak or
// undefined behaviour is a finding.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace rummage::fuzz {

inline std::string Text(const uint8_t* data, size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

// A scratch folder of this process (tmpfs when there is one): inputs are written there for file loaders. Removed at
// exit, and by scripts/fuzz.sh after a run (libFuzzer may end without running exit handlers).
inline std::string ScratchDir() {
  static const std::string dir = [] {
    const std::string base = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    std::string d = base + "/rummage-fuzz-" + std::to_string(getpid());
    std::filesystem::create_directories(d);
    static const std::string removed_at_exit = d;
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(removed_at_exit, ec);
    });
    return d;
  }();
  return dir;
}

inline std::string WriteScratch(const std::string& name, const std::string& text) {
  const std::string path = ScratchDir() + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path;
}

}  // namespace rummage::fuzz
