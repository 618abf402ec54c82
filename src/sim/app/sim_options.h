#pragma once

/// deltasim's command line (docs/design.md §8): defaults < --config FILE.json < flags.
/// An option that takes a value always takes the next token, so negative numbers are values.

/// The most worker threads it serves them from.
constexpr int kMaxThreads = 256;

#include <QString>
#include <QStringList>

#include <deltalab/sim/sim_config.h>

namespace deltalab::sim {

struct SimOptions {
    SimConfig config = SimConfig::labDefaults();
    int robots = 1;       ///< robots on consecutive ports (or each on a free port for --port 0)
    int threads = 0;      ///< worker threads serving the robots; 0 = one per core
    bool verbose = false; ///< log connections to stderr
    bool help = false;
    bool version = false; ///< --version: print it and stop
    QString error;        ///< empty when the command line is usable

    bool ok() const { return error.isEmpty(); }
};

/// Parses `arguments` (without the program name).
SimOptions parseSimOptions(const QStringList& arguments);

/// The --help text.
QString simUsage();

} // namespace deltalab::sim
