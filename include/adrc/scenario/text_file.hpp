// Reading a whole file, and writing a result file atomically: the text goes to a temporary file beside
// the target (<path>.tmp-<pid>-<k>), which is then renamed over it. Readers see
// the old file or the whole new one, never a part; if anything fails (or the
// process dies) before the rename, the target is untouched.
#pragma once

#include <string>

namespace adrc::scenario {

// The whole file; a ScenarioError "<path>: cannot open <what>: no such file"
// (or: is a directory, cannot be read).
std::string read_text_file(const std::string& path, const std::string& what = "file");

// Writes text to path atomically; a ScenarioError naming the path if it
// cannot be written (the temporary file is removed).
void write_text_file(const std::string& path, const std::string& text);

}  // namespace adrc::scenario
