#include "foresight/io/plot.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

#include "foresight/common/atomic_file.h"

namespace foresight {
namespace {

// gnuplot strings in single quotes: a quote is doubled, and a line break (which would end the
// string and start a gnuplot command, `system(...)` included) becomes a space. Titles and
// labels come from experiment files.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "''";
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "'";
}

// Runs gnuplot on `script` (an argument vector, no shell), its output into `log`; returns its
// exit status, or -1 if it could not be started.
int runGnuplot(const std::filesystem::path& script, const std::filesystem::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::string program = "gnuplot", path = script.string();
  char* argv[] = {program.data(), path.data(), nullptr};
  pid_t pid = 0;
  const int started = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (started != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

void writePlotPng(const std::filesystem::path& png, const std::vector<PlotPanel>& panels,
                  int columns, int width_px, int height_px) {
  if (panels.empty()) throw std::invalid_argument("plot: no panels");
  const int rows = (int(panels.size()) + columns - 1) / columns;
  std::ostringstream s;
  const std::filesystem::path tmp_png =
      png.parent_path() / (png.filename().string() + ".tmp." + std::to_string(getpid()) + ".png");
  s << "set terminal pngcairo size " << width_px << "," << height_px
    << " font 'sans,9' noenhanced\n";
  s << "set output " << quoted(tmp_png.string()) << "\n";
  s << "set datafile missing 'nan'\nset key bottom right\nset grid\n";
  s << "set multiplot layout " << rows << "," << columns << "\n";
  int block = 0;
  for (const PlotPanel& p : panels) {
    for (const PlotSeries& series : p.series) {
      s << "$d" << block++ << " << EOD\n";
      const bool band = !series.y_low.empty();
      if (band && (series.y_low.size() != series.x.size() ||
                   series.y_high.size() != series.x.size())) {
        throw std::invalid_argument("plot: band of '" + series.label + "' has the wrong size");
      }
      for (size_t i = 0; i < series.x.size(); ++i) {
        auto v = [](double x) {
          std::ostringstream o;
          if (std::isfinite(x)) {
            o.precision(10);
            o << x;
          } else {
            o << "nan";
          }
          return o.str();
        };
        s << v(series.x[i]) << ' ' << v(series.y[i]);
        if (band) s << ' ' << v(series.y_low[i]) << ' ' << v(series.y_high[i]);
        s << '\n';
      }
      s << "EOD\n";
    }
  }
  block = 0;
  for (const PlotPanel& p : panels) {
    s << "set title " << quoted(p.title) << "\nset xlabel " << quoted(p.x_label)
      << "\nset ylabel " << quoted(p.y_label) << "\n";
    if (p.y_max > p.y_min) {
      s << "set yrange [" << p.y_min << ":" << p.y_max << "]\n";
    } else {
      s << "set autoscale y\n";
    }
    if (!p.x_labels.empty()) {
      s << "set xtics rotate by -30 (";
      for (size_t i = 0; i < p.x_labels.size(); ++i) {
        s << (i ? ", " : "") << quoted(p.x_labels[i]) << ' ' << i;
      }
      s << ")\nset xrange [-0.6:" << double(p.x_labels.size()) - 0.4 << "]\n";
    } else {
      s << "set xtics autofreq norotate\nset autoscale x\n";
    }
    s << "set boxwidth 0.6\nplot ";
    for (size_t i = 0; i < p.series.size(); ++i) {
      const std::string d = "$d" + std::to_string(block++);
      const std::string colour = " lc " + std::to_string(i + 1);
      s << (i ? ", " : "");
      if (!p.series[i].y_low.empty()) {
        s << d << " using 1:3:4 with filledcurves fs transparent solid 0.2 noborder" << colour
          << " notitle, ";
      }
      if (p.series[i].boxes) {
        s << d << " using 1:2 with boxes fs solid 0.6" << colour << " title "
          << quoted(p.series[i].label);
      } else {
        s << d << " using 1:2 with lines lw 2" << colour << " title " << quoted(p.series[i].label);
      }
    }
    if (p.series.empty()) s << "NaN notitle";
    s << "\n";
  }
  s << "unset multiplot\nset output\n";
  ensureDirectory(png.parent_path().empty() ? std::filesystem::path(".") : png.parent_path());
  // The script and gnuplot's messages go in a private folder (mkdtemp: mode 0700, a name
  // nobody can predict), removed after; nothing else is written outside the PNG's folder.
  std::string work_name = (std::filesystem::temp_directory_path() / "foresight_plot_XXXXXX").string();
  if (!mkdtemp(work_name.data())) {
    throw std::runtime_error(png.string() + ": cannot create a temporary folder for gnuplot");
  }
  const std::filesystem::path work(work_name);
  const std::filesystem::path script = work / "plot.gp", log = work / "gnuplot.log";
  int rc = -1;
  std::string err;
  try {
    writeFileAtomic(script, s.str());
    rc = runGnuplot(script, log);
    std::ifstream f(log);
    err.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  } catch (...) {
    std::filesystem::remove_all(work);
    throw;
  }
  std::filesystem::remove_all(work);
  if (rc != 0 || !std::filesystem::exists(tmp_png)) {
    std::filesystem::remove(tmp_png);
    throw std::runtime_error(png.string() + ": gnuplot failed (is gnuplot-nox installed? " +
                             "scripts/setup.sh installs it): " + err.substr(0, 400));
  }
  std::filesystem::rename(tmp_png, png);
}

}  // namespace foresight
