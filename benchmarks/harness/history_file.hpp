#pragma once
// A suite run's history.csv, kept plain or compressed (history.csv.gz): a suite file with
// `histories: gzip` stores each finished run's history compressed (docs/suites.md#histories), and
// every reader takes either form. A run still in progress always has the plain file, which it
// appends to as evaluations finish.
#include <string>

namespace ismc::bench {

// The text of DIR/history.csv, or of DIR/history.csv.gz decompressed; InputError naming the
// folder if it has neither (or the compressed file is damaged).
std::string read_run_history(const std::string& dir);
// Whether DIR has a history in either form.
bool has_run_history(const std::string& dir);
// Writes `text` as DIR/history.csv.gz (atomically: a temporary file renamed) and removes a plain
// DIR/history.csv.
void write_compressed_history(const std::string& dir, const std::string& text);

}  // namespace ismc::bench
