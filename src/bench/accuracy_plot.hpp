// The error-vs-time plot of `lambert bench accuracy`: writes accuracy-plot.dat and accuracy.gp
// into the output folder and runs gnuplot (Debian package gnuplot-nox) on them to make
// accuracy.png. gnuplot is needed for the PNG only: without it the data and script are still
// written and the plot is skipped.
//
// Layout: one row of panels per scene; left interior RMS, right edge RMS, against frame time,
// both axes logarithmic (an RMS of 0 is drawn at 0.01). One curve per configuration family
// (tessellation sweep), point shape by image size; the Pareto front per size as a dashed line
// through open circles, its points labelled.
#pragma once

#include <filesystem>
#include <string>

#include "bench/accuracy_run.hpp"

namespace lambert::bench {

struct PlotOutcome {
    bool made = false;    // accuracy.png was written
    std::string message;  // one line: where it is, or why it was skipped
};

// Throws std::runtime_error when the data or script cannot be written; a missing or failing
// gnuplot is not an error (see PlotOutcome).
PlotOutcome write_plot(const std::filesystem::path& dir, const BenchResult& result);

}  // namespace lambert::bench
