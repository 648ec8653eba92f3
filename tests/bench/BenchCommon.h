// SPDX-License-Identifier: MIT
#pragma once
// Shared by the benchmark sources: nothing yet but the includes every case needs.
#include <benchmark/benchmark.h>
