// What every fuzz target shares: the readers and the TOML loader take a
// path, so each input is written to one file per process first; and a
// broken promise (an invariant of the interface, not a crash) aborts, so
// that libFuzzer saves the input like any crash.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace edflow::fuzz {

// Writes data to this process's input file (in $TMPDIR, removed at exit),
// named with the given ending (".aedat4", ".toml": only detection by name
// looks at it), and returns its path.
const std::string& write_input(const uint8_t* data, size_t size, const std::string& ending);

// Prints "broken promise: what" and aborts.
[[noreturn]] void broken(const std::string& what);

}  // namespace edflow::fuzz
