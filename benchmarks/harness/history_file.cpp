#include "benchmarks/harness/history_file.hpp"

#include <zlib.h>

#include <filesystem>

#include "core/util/errors.hpp"
#include "core/util/text_file.hpp"

namespace ismc::bench {
namespace fs = std::filesystem;

std::string read_run_history(const std::string& dir) {
  const std::string plain = dir + "/history.csv", packed = plain + ".gz";
  if (fs::exists(plain)) return read_text_file(plain);
  if (!fs::exists(packed))
    throw InputError(dir + ": no history.csv or history.csv.gz in this run folder");
  gzFile f = gzopen(packed.c_str(), "rb");
  if (f == nullptr) throw InputError(packed + ": cannot open");
  std::string text;
  char head[2];
  if (gzread(f, head, 2) != 2 || gzdirect(f) == 1) {  // zlib would pass a plain file through
    gzclose(f);
    throw InputError(packed + ": not a gzip file");
  }
  text.append(head, 2);
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(n));
  int err = Z_OK;
  const std::string why = gzerror(f, &err);  // a copy: the text lives in f, freed by gzclose
  gzclose(f);
  if (n < 0 || (err != Z_OK && err != Z_STREAM_END))
    throw InputError(packed + ": damaged gzip file (" + why + ")");
  return text;
}

bool has_run_history(const std::string& dir) {
  return fs::exists(dir + "/history.csv") || fs::exists(dir + "/history.csv.gz");
}

void write_compressed_history(const std::string& dir, const std::string& text) {
  const std::string packed = dir + "/history.csv.gz", tmp = packed + ".tmp";
  gzFile f = gzopen(tmp.c_str(), "wb9");
  if (f == nullptr) throw InputError(tmp + ": cannot write");
  const bool ok = text.empty() || gzwrite(f, text.data(), static_cast<unsigned>(text.size())) ==
                                      static_cast<int>(text.size());
  if (gzclose(f) != Z_OK || !ok) {
    fs::remove(tmp);
    throw InputError(tmp + ": cannot write");
  }
  fs::rename(tmp, packed);
  fs::remove(dir + "/history.csv");
}

}  // namespace ismc::bench
