// Figures through gnuplot (Debian's gnuplot-nox, pngcairo terminal): labelled axes and legends
// that a hand-rolled rasterizer would not have. The script is fed on gnuplot's standard input.
#ifndef INGRESS_SCENARIOS_GNUPLOT_H_
#define INGRESS_SCENARIOS_GNUPLOT_H_

#include <string>
#include <utility>
#include <vector>

#include "core/result.h"

namespace ingress::scenarios {

// Runs `script` (its terminal set, no output) with the output going to a temporary file beside
// `path`, renamed to `path` when gnuplot succeeds (DESIGN.md: every output file is written
// atomically). An error when gnuplot is missing or reports one.
Status PlotToFile(const std::string& script, const std::string& path);

// A gnuplot inline data block ($name << EOD ... EOD) of one value per line.
std::string DataBlock(const std::string& name, const std::vector<double>& values);
// The same with (x, y) pairs.
std::string DataBlock(const std::string& name,
                      const std::vector<std::pair<double, double>>& points);

// Text safe inside a gnuplot double-quoted string.
std::string Quoted(const std::string& text);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_GNUPLOT_H_
