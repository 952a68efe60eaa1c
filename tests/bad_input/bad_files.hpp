// Helpers of the bad-input sweep: a temporary folder per test run, text edits of a good file,
// and the check that a loader's Error names what it must.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace bad_input {

// A fresh folder under the system's temp folder, removed at exit.
const std::string& temp_dir();
// Writes text to temp_dir()/name and gives the path.
std::string write_file(const std::string& name, const std::string& text);
// `text` with the first occurrence of `from` replaced by `to`; the test fails if `from` is absent
// (a case that edits nothing would test the good file).
std::string edit(const std::string& text, const std::string& from, const std::string& to);

// One bad input: a name, the file's text, and what the message must contain (the key, the value).
struct Case {
  std::string name;
  std::string text;
  std::vector<std::string> expect;
};

// A loader given a path, giving its error message (the test fails if the file loads).
using LoadError = std::function<std::string(const std::string& path)>;

// One section per case: written to temp_dir()/<stem>_<n><ext>, its error must start with the
// path and `separator` and contain every expected piece.
void check_cases(const std::vector<Case>& cases, const std::string& stem, const std::string& ext,
                 const std::string& separator, const LoadError& load_error);

// A folder, /dev/zero and a sparse 17 MiB file given as a `kind` ("map", "scenario", "YAML")
// are refused, naming the path and why. Each loader's own messages (a missing file) stay in its test.
void check_file_kinds(const std::string& kind, const std::string& ext, const LoadError& load_error);

}  // namespace bad_input
