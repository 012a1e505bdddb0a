// Files nobody here wrote: every mesh file of Debian's assimp-testmodels (a
// format Assimp reads, by extension) in a scene framed around it, rendered by
// every configuration (raytrace --list-configs; each one's executable rt-NAME in BIN).
// Each file must either render, with the same image (0 pixels over 2/255) in
// every double configuration, or be refused with a located message
// ("file[:line]: ...") that is the same in every configuration. Prints one
// line per file and a table by format; exit status 1 on any violation.
//   assimp_models_check BIN IMGDIFF MODELS_DIR OUT_DIR WxH all|sample [CONFIGS]
// sample: the smallest file of each extension only; CONFIGS: a regex of the
// configurations to run (default every one; 3dla double always runs first).
#include <assimp/Importer.hpp>
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "assets/error.hpp"
#include "assets/mesh_file.hpp"

namespace fs = std::filesystem;

namespace {

struct Run {
  int status = 0;
  std::string output;
};

// Runs a command line (arguments quoted), its stdout and stderr together.
Run run(const std::string& command) {
  Run r;
  std::FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return {-1, "popen failed"};
  std::array<char, 4096> buffer{};
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), p)) > 0;) r.output.append(buffer.data(), n);
  const int status = pclose(p);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

// A word for the shell, in single quotes.
std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A word for the scene format, in double quotes (docs/scene-format.md).
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

// The error line of a refused run ("raytrace: error: " or the message itself).
std::string message_of(const std::string& output) {
  std::istringstream in(output);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

// A scene with the camera looking at the mesh's bounding box from 2.5 half
// diagonals away, a light above the camera.
std::string framed_scene(const std::string& mesh_path, const rt::Mesh& mesh) {
  std::array<double, 3> lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const auto& p : mesh.positions)
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
  std::array<double, 3> c{};
  double r2 = 0;
  for (int i = 0; i < 3; ++i) c[i] = (lo[i] + hi[i]) / 2, r2 += (hi[i] - lo[i]) * (hi[i] - lo[i]) / 4;
  const double r = std::sqrt(r2) > 0 ? std::sqrt(r2) : 1;
  const double d = 2.5 * r / std::sqrt(0.36 + 0.25 + 1);
  std::ostringstream s;
  s.precision(17);
  s << "camera\n  position " << c[0] + 0.6 * d << " " << c[1] + 0.5 * d << " " << c[2] + d << "\n  look_at " << c[0]
    << " " << c[1] << " " << c[2] << "\n  fov 45\nend\nlight\n  position " << c[0] + 0.6 * d << " " << c[1] + 2 * d
    << " " << c[2] + d << "\nend\nmaterial m\n  diffuse 0.8 0.7 0.6\nend\nobject o\n  mesh " << quoted(mesh_path)
    << "\nend\n";
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 7 && argc != 8) {
    std::cerr << "usage: assimp_models_check BIN IMGDIFF MODELS_DIR OUT_DIR WxH all|sample [CONFIGS]\n";
    return 2;
  }
  const bool sample = std::string(argv[6]) == "sample";
  // Assimp 5.2's glTF 2 importer grows without bound on one of the package's
  // files (docs/assets.md): this process and the renders it runs get 4 GiB
  // of address space, so that such a file is an allocation failure.
  const rlimit address_space{rlim_t(4) << 30, rlim_t(4) << 30};
  setrlimit(RLIMIT_AS, &address_space);
  const std::regex wanted(argc == 8 ? argv[7] : ".*");
  const fs::path bin = argv[1], out = argv[4];
  const std::string imgdiff = argv[2], size = argv[5];
  const fs::path models = argv[3];
  fs::remove_all(out);
  fs::create_directories(out);

  std::vector<std::string> configs;  // every configuration, the reference 3dla double first
  const Run list = run(shell_quoted((bin / "raytrace").string()) + " --list-configs");
  std::istringstream names(list.output);
  for (std::string name; std::getline(names, name);)
    if (name == "3dla-double" || std::regex_match(name, wanted)) configs.push_back("rt-" + name);
  std::sort(configs.begin(), configs.end(), [](const std::string& a, const std::string& b) {
    return (a == "rt-3dla-double") != (b == "rt-3dla-double") ? a == "rt-3dla-double" : a < b;
  });
  if (configs.empty() || configs.front() != "rt-3dla-double") {
    std::cerr << "assimp_models_check: " << (bin / "raytrace").string() << " --list-configs (exit " << list.status
              << ") does not list 3dla-double:\n"
              << list.output;
    return 1;
  }

  Assimp::Importer importer;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(models))
    if (e.is_regular_file() && !e.path().extension().empty() &&
        importer.IsExtensionSupported(e.path().extension().string()))
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (sample) {  // the smallest file of each extension
    std::map<std::string, fs::path> smallest;
    for (const fs::path& f : files) {
      std::string ext = f.extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
      auto [it, added] = smallest.emplace(ext, f);
      if (!added && fs::file_size(f) < fs::file_size(it->second)) it->second = f;
    }
    files.clear();
    for (const auto& [ext, f] : smallest) files.push_back(f);
    std::sort(files.begin(), files.end());
  }

  struct Tally {
    int rendered = 0;
    std::map<std::string, int> refused;  // by reason
  };
  std::map<std::string, Tally> by_format;
  int violations = 0, index = 0;
  for (const fs::path& file : files) {
    std::string format = file.extension().string().substr(1);
    std::transform(format.begin(), format.end(), format.begin(),
                   [](unsigned char ch) { return char(std::tolower(ch)); });
    const fs::path scene = out / ("m" + std::to_string(index++) + ".scene");
    std::string loaded_error;
    rt::Mesh mesh;
    try {
      mesh = rt::load_mesh_file(file.string());
    } catch (const rt::InputError& e) {
      loaded_error = e.what();
    }
    if (!loaded_error.empty()) mesh.positions = {{0, 0, 0}, {1, 1, 1}};  // the scene is refused all the same
    std::ofstream(scene) << framed_scene(file.string(), mesh);
    std::string verdict, reference_message;
    bool rendered = false;
    for (std::size_t k = 0; k < configs.size(); ++k) {
      const std::string& c = configs[k];
      const fs::path png = out / (scene.stem().string() + "-" + c + ".png");
      const Run r = run(shell_quoted((bin / c).string()) + " --scene " + shell_quoted(scene.string()) + " --out " +
                        shell_quoted(png.string()) + " --size " + size + " --threads 1 --quiet");
      std::string problem;
      if (r.status == 0) {
        if (k == 0) rendered = true;
        if (!rendered)
          problem = c + " renders what 3dla double refuses";
        else if (k > 0 && c.ends_with("-double")) {
          const fs::path ref = out / (scene.stem().string() + "-" + configs[0] + ".png");
          const Run d =
              run(shell_quoted(imgdiff) + " " + shell_quoted(ref.string()) + " " + shell_quoted(png.string()));
          std::smatch m;
          if (!std::regex_search(d.output, m, std::regex(R"(pixels_over_2_of_255 +(\d+))")) || m[1] != "0")
            problem = c + " differs from 3dla double: " + message_of(d.output);
        }
      } else if (r.status == 1) {
        const std::string msg = message_of(r.output);
        if (k == 0) reference_message = msg;
        if (rendered)
          problem = c + " refuses what 3dla double renders: " + msg;
        else if (msg != reference_message)
          problem = c + " refuses with another message: " + msg;
        else if (!std::regex_search(msg, std::regex(R"(^[^ :]+(:\d+)+: .+)")))
          problem = c + ": message not located: " + msg;
      } else {
        problem = c + ": exit " + std::to_string(r.status) + ": " + message_of(r.output);
      }
      if (!problem.empty()) {
        ++violations;
        std::cout << "FAIL " << file.string() << ": " << problem << "\n";
        break;
      }
    }
    Tally& t = by_format[format];
    if (rendered) {
      ++t.rendered;
      std::cout << "rendered " << file.string() << " (" << mesh.triangles.size() << " triangles)\n";
    } else {
      // The reason: the message after the file's name, numbers dropped.
      std::string reason = loaded_error.empty() ? reference_message : loaded_error;
      if (const auto at = reason.find(file.string()); at != std::string::npos)
        reason = reason.substr(at + file.string().size());
      reason = std::regex_replace(reason, std::regex(R"(^(:\d+)*: )"), "");
      reason = std::regex_replace(reason, std::regex(R"(\d+)"), "N");
      reason = std::regex_replace(reason, std::regex(R"('[^']*'|"[^"]*")"), "'...'");
      if (reason.size() > 90) reason = reason.substr(0, 90) + "...";
      ++t.refused[reason];
      std::cout << "refused " << file.string() << ": " << reference_message << "\n";
    }
  }
  std::cout << "\n| format | files | rendered | refused, and why |\n|---|---|---|---|\n";
  for (const auto& [format, t] : by_format) {
    int refused = 0;
    std::string why;
    for (const auto& [reason, n] : t.refused)
      refused += n, why += (why.empty() ? "" : "; ") + std::to_string(n) + ": " + reason;
    std::cout << "| " << format << " | " << t.rendered + refused << " | " << t.rendered << " | " << why << " |\n";
  }
  std::cout << files.size() << " files, " << configs.size() << " configurations, " << violations << " violations\n";
  return violations ? 1 : 0;
}
