// Helpers of the bad-input sweep: a temporary folder per test run, text edits of a good file,
// and the check that a loader's Error names what it must.
#pragma once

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

}  // namespace bad_input
