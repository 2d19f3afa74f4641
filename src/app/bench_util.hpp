// The benchmarks' timing helpers live in core (telenano/core/bench_timing.hpp).
#pragma once

#include "telenano/core/bench_timing.hpp"
