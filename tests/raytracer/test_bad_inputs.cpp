// The bad-input table (bad_inputs.table, format described at its top): each
// case runs a ray tracer executable in a fresh directory that holds an
// existing output file and the case's generated files, then checks the exit
// status, the message, that the existing output is untouched on error (a PNG
// on success), that no other file appeared or changed in the directory (no
// temporary left behind), and the child's peak memory (getrusage).
#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/config.hpp"
#include "assets/sanitizer.hpp"

namespace {

namespace fs = std::filesystem;
using rt::kAddressSanitizer;

// The child's peak RSS bound. Under AddressSanitizer the child also holds its
// shadow memory (an eighth of what it maps) and up to 256 MiB of freed blocks
// in quarantine (ASan's default quarantine_size_mb): the table's bound is the
// Release build's, and holds there.
long long peak_rss_bound_kib(long long memory_mib) {
  return (kAddressSanitizer ? memory_mib * 9 / 8 + 256 : memory_mib) * 1024;
}

struct GeneratedFile {
  std::string kind, name;  // kind: text, png, png-header, sparse, dir, fifo
  std::string text;
  long long a = 0, b = 0;  // png: width, height; sparse: bytes
};

struct Case {
  std::string name;
  int line = 0;
  int exit_status = -1;
  std::string message;
  std::vector<std::string> args;
  std::vector<GeneratedFile> files;
  std::vector<std::string> outputs;  // besides out.png: replaced on success, kept on error
  long long memory_mib = 200;        // peak RSS bound of the child
  long long address_mib = 2048;      // RLIMIT_AS of the child (none under AddressSanitizer)
  long long stack_kib = 0;           // RLIMIT_STACK of the child, 0: as inherited
};

std::vector<std::string> split(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// A case named with @CONFIG@: one case per configuration of the registry,
// its name with the configuration's ('_' for '-'), @CONFIG@ in the run line
// its options.
std::vector<Case> per_configuration(const std::vector<Case>& cases) {
  std::vector<Case> out;
  for (const Case& k : cases) {
    auto at = k.name.find("@CONFIG@");
    if (at == std::string::npos) {
      out.push_back(k);
      continue;
    }
    for (const rt::Config& config : rt::configs()) {
      Case c = k;
      std::string id = config.name();
      std::replace(id.begin(), id.end(), '-', '_');
      c.name.replace(at, 8, id);
      std::vector<std::string> options = {"--model", std::string(config.model)};
      if (config.impl) options.insert(options.end(), {"--impl", std::string(rt::impl_name(config.impl))});
      options.insert(options.end(), {"--precision", std::string(rt::precision_name(config.precision))});
      c.args.clear();
      for (const std::string& a : k.args)
        if (a == "@CONFIG@")
          c.args.insert(c.args.end(), options.begin(), options.end());
        else
          c.args.push_back(a);
      out.push_back(std::move(c));
    }
  }
  return out;
}

std::vector<Case> read_table(const std::string& path) {
  std::ifstream in(path);
  std::vector<Case> cases;
  std::string raw;
  Case* c = nullptr;
  auto bad = [&](int line, const std::string& what) {
    throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
  };
  for (int line = 1; std::getline(in, raw); ++line) {
    if (c && raw.rfind("  | ", 0) == 0) {  // a line of the last text file
      if (c->files.empty() || c->files.back().kind != "text") bad(line, "'|' line outside a file");
      c->files.back().text += raw.substr(4) + "\n";
      continue;
    }
    if (c && raw == "  |") {
      c->files.back().text += "\n";
      continue;
    }
    std::vector<std::string> w = split(raw.substr(0, raw.find(" #")));
    if (w.empty() || w[0][0] == '#') continue;
    const std::string rest = raw.substr(raw.find(w[0]) + w[0].size() + (w.size() > 1 ? 1 : 0));
    if (w[0] == "case") {
      if (w.size() != 2) bad(line, "case NAME");
      cases.push_back({});
      c = &cases.back();
      c->name = w[1];
      std::string plain = c->name;
      if (auto at = plain.find("@CONFIG@"); at != std::string::npos) plain.erase(at, 8);
      if (plain.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") !=
          std::string::npos)
        bad(line, "a case name is letters, digits and '_' (and at most one @CONFIG@)");
      c->line = line;
    } else if (!c) {
      bad(line, "expected 'case NAME'");
    } else if (w[0] == "exit") {
      c->exit_status = std::stoi(w.at(1));
    } else if (w[0] == "message") {
      c->message = rest;
    } else if (w[0] == "run") {
      c->args.assign(w.begin() + 1, w.end());
    } else if (w[0] == "output") {
      c->outputs.push_back(w.at(1));
    } else if (w[0] == "memory") {
      c->memory_mib = std::stoll(w.at(1));
    } else if (w[0] == "stack") {
      c->stack_kib = std::stoll(w.at(1));
    } else if (w[0] == "address-space") {
      c->address_mib = std::stoll(w.at(1));
    } else if (w[0] == "file" || w[0] == "dir" || w[0] == "fifo") {
      c->files.push_back({w[0] == "file" ? "text" : w[0], w.at(1), "", 0, 0});
    } else if (w[0] == "png" || w[0] == "png-header") {
      c->files.push_back({w[0], w.at(1), "", std::stoll(w.at(2)), std::stoll(w.at(3))});
    } else if (w[0] == "sparse") {
      c->files.push_back({"sparse", w.at(1), "", std::stoll(w.at(2)), 0});
    } else {
      bad(line, "unknown directive '" + w[0] + "'");
    }
  }
  for (const Case& k : cases)
    if (k.exit_status < 0 || k.args.empty() || (k.exit_status != 0 && k.message.empty()))
      throw std::runtime_error(path + ":" + std::to_string(k.line) + ": case needs exit, message and run");
  return per_configuration(cases);
}

void put_u32(std::string& s, uint32_t v) {
  for (int k = 3; k >= 0; --k) s += char((v >> (8 * k)) & 0xff);
}

// Signature, IHDR claiming width x height (8-bit RGB), an empty IDAT, IEND:
// a header that libpng accepts, with no pixels behind it.
std::string png_header_only(uint32_t width, uint32_t height) {
  std::string png("\x89PNG\r\n\x1a\n", 8);
  auto chunk = [&](const char* type, const std::string& data) {
    put_u32(png, uint32_t(data.size()));
    std::string body = std::string(type, 4) + data;
    png += body;
    put_u32(png, uint32_t(crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()))));
  };
  std::string ihdr;
  put_u32(ihdr, width);
  put_u32(ihdr, height);
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);
  chunk("IHDR", ihdr);
  chunk("IDAT", std::string("\x78\x01\x03\x00\x00\x00\x00\x01", 8));
  chunk("IEND", "");
  return png;
}

// A valid gray width x height PNG, written row by row (small file, large image).
void write_valid_png(const std::string& path, uint32_t width, uint32_t height) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_TRUE(f);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_compression_level(png, 1);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  std::vector<png_byte> row(width, 128);
  for (uint32_t y = 0; y < height; ++y) png_write_row(png, row.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}

std::string substitute(std::string s, const std::map<std::string, std::string>& vars) {
  for (const auto& [key, value] : vars)
    for (std::size_t p; (p = s.find(key)) != std::string::npos;) s.replace(p, key.size(), value);
  return s;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every entry of the directory (hidden ones too) with its size and modification time.
std::map<std::string, std::string> listing(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::error_code ec;
    auto size = e.is_regular_file(ec) ? e.file_size(ec) : 0;
    out[e.path().filename().string()] =
        std::to_string(size) + "@" + std::to_string(e.last_write_time(ec).time_since_epoch().count());
  }
  return out;
}

struct ChildResult {
  int status = -1;  // exit status, or -signal
  long long peak_rss_kib = 0;
  std::string output;
};

ChildResult run_child(const std::vector<std::string>& args, const fs::path& log, const Case& c) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = fork();
  if (pid == 0) {
    FILE* out = std::fopen(log.c_str(), "w");
    dup2(fileno(out), 1);
    dup2(fileno(out), 2);
    rlimit cpu{60, 60};
    setrlimit(RLIMIT_CPU, &cpu);  // a hang becomes SIGXCPU
    if (c.stack_kib > 0) {
      rlimit stack{rlim_t(c.stack_kib) << 10, rlim_t(c.stack_kib) << 10};
      setrlimit(RLIMIT_STACK, &stack);  // the main thread's stack
    }
    if (!kAddressSanitizer) {
      rlimit as{rlim_t(c.address_mib) << 20, rlim_t(c.address_mib) << 20};
      setrlimit(RLIMIT_AS, &as);  // a runaway allocation fails fast instead of swapping
    }
    execv(argv[0], argv.data());
    std::perror("execv");
    _exit(127);
  }
  ChildResult r;
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  r.peak_rss_kib = usage.ru_maxrss;
  r.output = read_file(log);
  return r;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, Row) {
  const Case& c = GetParam();
  if (kAddressSanitizer && c.address_mib != Case{}.address_mib) GTEST_SKIP() << "needs an address-space limit";
  const fs::path base = fs::temp_directory_path() / ("rt_bad_input_" + std::to_string(getpid()) + "_" + c.name);
  const fs::path dir = base / "dir", log = base / "output.txt";
  fs::remove_all(base);
  fs::create_directories(dir);
  const fs::path out = dir / "out.png";
  const std::string existing = "an existing output, to be kept on error\n";
  std::ofstream(out, std::ios::binary) << existing;
  const std::map<std::string, std::string> vars{
      {"@DIR@", dir.string()}, {"@OUT@", out.string()}, {"@DATA@", RT_TEST_DATA_DIR}};
  for (const GeneratedFile& f : c.files) {
    const fs::path p = dir / f.name;
    if (f.kind == "text") std::ofstream(p, std::ios::binary) << substitute(f.text, vars);
    if (f.kind == "dir") fs::create_directories(p);
    if (f.kind == "fifo") {
      ASSERT_EQ(mkfifo(p.c_str(), 0600), 0);
    }
    if (f.kind == "png-header") std::ofstream(p, std::ios::binary) << png_header_only(uint32_t(f.a), uint32_t(f.b));
    if (f.kind == "png") write_valid_png(p.string(), uint32_t(f.a), uint32_t(f.b));
    if (f.kind == "sparse") {
      std::ofstream(p, std::ios::binary).close();
      fs::resize_file(p, std::uintmax_t(f.a));
    }
  }
  std::vector<std::string> args;
  for (const std::string& a : c.args) args.push_back(substitute(a, vars));
  args[0] = (fs::path(RT_BIN_DIR) / args[0]).string();
  auto before = listing(dir);
  std::vector<std::string> outputs{"out.png"};
  outputs.insert(outputs.end(), c.outputs.begin(), c.outputs.end());
  std::map<std::string, std::string> kept;
  for (const std::string& o : outputs) kept[o] = read_file(dir / o), before.erase(o);

  const ChildResult r = run_child(args, log, c);
  const std::string where =
      std::string("bad_inputs.table:") + std::to_string(c.line) + " (" + c.name + ")\n--- output:\n" + r.output;
  EXPECT_EQ(r.status, c.exit_status) << where;
  EXPECT_NE(r.output.find(substitute(c.message, vars)), std::string::npos) << "expected '" << c.message << "'\n"
                                                                           << where;
  if (c.exit_status == 0) {
    EXPECT_EQ(read_file(out).substr(0, 4), "\x89PNG") << "the output was not replaced by a PNG\n" << where;
  }
  for (const std::string& o : outputs) {
    if (c.exit_status == 0)
      EXPECT_NE(read_file(dir / o), kept[o]) << o << " was not replaced\n" << where;
    else
      EXPECT_EQ(read_file(dir / o), kept[o]) << o << " was changed\n" << where;
  }
  auto after = listing(dir);
  for (const std::string& o : outputs) after.erase(o);
  EXPECT_EQ(after, before) << "files appeared or changed in the output directory\n" << where;
  EXPECT_LE(r.peak_rss_kib, peak_rss_bound_kib(c.memory_mib)) << "peak memory of the child\n" << where;
  if (!::testing::Test::HasFailure()) fs::remove_all(base);
}

std::vector<Case> table() {
  try {
    return read_table(RT_BAD_INPUT_TABLE);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::exit(1);
  }
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::ValuesIn(table()),
                         [](const ::testing::TestParamInfo<Case>& param) { return param.param.name; });

}  // namespace
