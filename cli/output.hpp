// Shared output helpers of the CLI: the step and event tables of simulate and
// replay and the run summary are certify/'s (run_tables.hpp); files written
// whole or not at all are report/'s (atomic_file.hpp); both included here for
// every command.
#pragma once

#include <fstream>
#include <functional>
#include <iosfwd>
#include <memory>
#include <streambuf>
#include <string>
#include <utility>
#include <vector>

#include "mrdfs/certify/run_tables.hpp"
#include "mrdfs/model/policy.hpp"
#include "mrdfs/report/atomic_file.hpp"
#include "mrdfs/model/simulate.hpp"
