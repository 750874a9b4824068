#include "orchard_nav/evaluation/gnuplot_plots.hpp"

#include <sys/wait.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "orchard_nav/evaluation/report_tables.hpp"

namespace orchard_nav::evaluation {

namespace {

namespace fs = std::filesystem;

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// A gnuplot string literal in double quotes.
std::string gpString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

int runQuiet(const std::string& command) {
  const int status = std::system(command.c_str());
  return (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
}

std::string scriptPathFor(const std::string& png) {
  fs::path p(png);
  p.replace_extension(".gp");
  return p.string();
}

std::string header(const std::string& terminal, const std::string& png, const std::string& title) {
  std::ostringstream s;
  s << "set terminal " << terminal << " size 1200,800\n"
    << "set output " << gpString(png) << "\n"
    << "set title " << gpString(title) << " noenhanced\n"
    << "set key outside right top noenhanced\n"
    << "set grid\n";
  return s.str();
}

void dataBlock(std::ostringstream& s, const std::string& name,
               const std::vector<std::pair<double, double>>& points) {
  s << "$" << name << " << EOD\n" << std::setprecision(9);
  for (const auto& [x, y] : points) {
    if (std::isfinite(x) && std::isfinite(y)) {
      s << x << ' ' << y << '\n';
    } else {
      s << '\n';  // a blank line: gnuplot breaks the curve here
    }
  }
  s << "EOD\n";
}

PlotOutcome render(const std::string& png, const std::string& script) {
  const GnuplotStatus g = detectGnuplot();
  if (!g.available) return {false, g.message};
  const std::string gp = scriptPathFor(png);
  try {
    writeTextFile(gp, script);
  } catch (const std::exception& e) {
    return {false, e.what()};
  }
  const std::string log = gp + ".log";
  const int rc = runQuiet("gnuplot " + shellQuote(gp) + " > " + shellQuote(log) + " 2>&1");
  std::ifstream lf(log);
  const std::string errors((std::istreambuf_iterator<char>(lf)), std::istreambuf_iterator<char>());
  std::error_code ec;
  fs::remove(log, ec);
  if (rc != 0) return {false, "gnuplot failed on " + gp + ":\n" + errors};
  if (!fs::exists(png) || fs::file_size(png) == 0) return {false, "gnuplot wrote no " + png};
  return {true, ""};
}

}  // namespace

GnuplotStatus detectGnuplot() {
  GnuplotStatus s;
  for (const char* terminal : {"pngcairo", "png"}) {
    const std::string cmd =
        std::string("gnuplot -e \"set terminal ") + terminal + "\" > /dev/null 2>&1";
    if (runQuiet(cmd) == 0) {
      s.available = true;
      s.terminal = terminal;
      return s;
    }
  }
  s.message =
      "gnuplot is not installed or has no PNG terminal (install the Debian package "
      "gnuplot-nox): plots were not drawn; tables and CSV files are still written";
  return s;
}

PlotOutcome plotTopDown(const std::string& png_path, const std::string& title,
                        const std::vector<LabelledTrajectory>& trajectories,
                        const std::vector<Point2>& task_path, const Obstacles& obstacles,
                        const std::vector<Point2>& waypoints) {
  const GnuplotStatus g = detectGnuplot();
  if (!g.available) return {false, g.message};
  std::ostringstream s;
  s << header(g.terminal, png_path, title) << "set size ratio -1\n"
    << "set xlabel \"x (m)\"\nset ylabel \"y (m)\"\n";
  // Objects do not take part in gnuplot's autoscaling: set the ranges from everything drawn.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  auto grow = [&](double x, double y, double r) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x - r);
    x1 = std::max(x1, x + r);
    y0 = std::min(y0, y - r);
    y1 = std::max(y1, y + r);
  };
  for (const auto& t : trajectories) {
    for (const auto& p : t.trajectory) grow(p.x, p.y, 0.0);
  }
  for (const auto& p : task_path) grow(p.x, p.y, 0.0);
  for (const auto& p : waypoints) grow(p.x, p.y, 0.0);
  for (const auto& c : obstacles.circles) grow(c.x, c.y, c.radius);
  for (const auto& c : obstacles.trunks) grow(c.x, c.y, c.radius);
  for (const auto& b : obstacles.boxes) grow(b.x, b.y, 0.5 * std::hypot(b.length, b.width));
  if (x0 <= x1) {
    const double margin = 0.05 * std::max({x1 - x0, y1 - y0, 1.0});
    s << "set xrange [" << x0 - margin << ":" << x1 + margin << "]\n"
      << "set yrange [" << y0 - margin << ":" << y1 + margin << "]\n";
  }
  int object = 1;
  auto circle = [&](const Circle& c, const char* colour) {
    s << "set object " << object++ << " circle at " << c.x << "," << c.y << " size " << c.radius
      << " fc rgb \"" << colour << "\" fs solid 0.6 noborder front\n";
  };
  for (const auto& c : obstacles.circles) circle(c, "#d62728");
  for (const auto& c : obstacles.trunks) circle(c, "#8c564b");
  for (const auto& b : obstacles.boxes) {
    const double c = std::cos(b.yaw), sn = std::sin(b.yaw);
    const double hl = 0.5 * b.length, hw = 0.5 * b.width;
    const double sx[5] = {1, -1, -1, 1, 1}, sy[5] = {1, 1, -1, -1, 1};
    s << "set object " << object++ << " polygon";
    for (int i = 0; i < 5; ++i) {
      s << (i == 0 ? " from " : " to ") << b.x + c * sx[i] * hl - sn * sy[i] * hw << ","
        << b.y + sn * sx[i] * hl + c * sy[i] * hw;
    }
    s << " fc rgb \"#d62728\" fs solid 0.6 noborder front\n";
  }
  std::vector<std::string> plots;
  if (!task_path.empty()) {
    std::vector<std::pair<double, double>> pts;
    for (const auto& p : task_path) pts.emplace_back(p.x, p.y);
    dataBlock(s, "path", pts);
    plots.push_back("$path with lines dt 2 lw 2 lc rgb \"black\" title \"task path\"");
  }
  if (!waypoints.empty()) {
    std::vector<std::pair<double, double>> pts;
    for (const auto& p : waypoints) pts.emplace_back(p.x, p.y);
    dataBlock(s, "waypoints", pts);
    plots.push_back("$waypoints with points pt 2 ps 1.5 lc rgb \"black\" title \"waypoints\"");
  }
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    std::vector<std::pair<double, double>> pts;
    for (const auto& p : trajectories[i].trajectory) pts.emplace_back(p.x, p.y);
    const std::string name = "traj" + std::to_string(i);
    dataBlock(s, name, pts);
    plots.push_back("$" + name + " with lines lw 2 title " + gpString(trajectories[i].label));
  }
  if (plots.empty()) return {false, "plotTopDown: nothing to plot"};
  s << "plot ";
  for (std::size_t i = 0; i < plots.size(); ++i) s << (i ? ", \\\n     " : "") << plots[i];
  s << "\n";
  return render(png_path, s.str());
}

PlotOutcome plotTimeSeries(const std::string& png_path, const std::string& title,
                           const std::string& y_label, const std::vector<TimeSeries>& series,
                           const std::vector<double>& reference) {
  const GnuplotStatus g = detectGnuplot();
  if (!g.available) return {false, g.message};
  std::ostringstream s;
  s << header(g.terminal, png_path, title) << "set xlabel \"t (s)\"\nset ylabel "
    << gpString(y_label) << " noenhanced\n";
  std::vector<std::string> plots;
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (series[i].t.size() != series[i].y.size()) {
      return {false,
              "plotTimeSeries: series '" + series[i].label + "' has t and y of different sizes"};
    }
    std::vector<std::pair<double, double>> pts;
    for (std::size_t k = 0; k < series[i].t.size(); ++k)
      pts.emplace_back(series[i].t[k], series[i].y[k]);
    const std::string name = "s" + std::to_string(i);
    dataBlock(s, name, pts);
    plots.push_back("$" + name + " with lines lw 2 title " + gpString(series[i].label));
  }
  for (double r : reference) {
    plots.push_back(std::to_string(r) + " with lines dt 2 lc rgb \"gray40\" notitle");
  }
  if (series.empty()) return {false, "plotTimeSeries: nothing to plot"};
  s << "plot ";
  for (std::size_t i = 0; i < plots.size(); ++i) s << (i ? ", \\\n     " : "") << plots[i];
  s << "\n";
  return render(png_path, s.str());
}

}  // namespace orchard_nav::evaluation
