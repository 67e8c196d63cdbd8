// The error-vs-time plot of `lambert bench accuracy`: writes accuracy-plot.dat and accuracy.gp
// into the output folder and runs gnuplot (Debian package gnuplot-nox) on them to make
// accuracy.png. gnuplot is needed for the PNG only: without it the data and script are still
// written and the plot is skipped.
//
// Layout: one row of panels per scene; one panel per (metric, image size): interior RMS at each
// size, then edge RMS at each size, against frame time, both axes logarithmic (an RMS of 0 is
// drawn at 0.01). Every panel has the same x range, and every panel of a metric the same y
// range, all whole decades. One curve per configuration family (tessellation sweep) with the
// same colour and point in every panel, so one key (under the title) serves all; the panel's
// Pareto front as a dashed line through open circles, labelled at its first and last point and
// wherever it improves on the last label by 15 % (no row of labels along a flat stretch).
// The textured floor's scenes follow, packed into rows: an interior panel each, one point per
// texture filter, with x and y ranges of their own, shared by the floor's panels.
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
