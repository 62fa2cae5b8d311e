// Cost of evaluating G-heuristics: the compiled Program (what the engine runs per reverse edge) against the
// tree-walking reference and a hand-written C++ version of the same formula, plus parse/print/hash/simplify.
// Goal: the paper's heuristic in at most 20 ns per evaluation.

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "gitstar/planner/heuristic/Builtins.h"
#include "gitstar/planner/heuristic/Heuristic.h"
#include "gitstar/planner/heuristic/Parser.h"
#include "gitstar/planner/heuristic/Program.h"
#include "gitstar/planner/heuristic/ProtectedMath.h"

using namespace gitstar::heuristic;

namespace
{
    /** A pool of plausible terminal vectors, so that branches see varying data as in a real search. */
    std::vector<std::vector<double>> terminalPool()
    {
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> value(0.0, 10.0);
        std::vector<std::vector<double>> pool(256, std::vector<double>(kTerminalCount));
        for (std::vector<double> &terminals : pool)
        {
            for (double &x : terminals)
            {
                x = value(rng);
            }
        }
        return pool;
    }

    void evaluateProgram(benchmark::State &state, const char *name, Program::Mode mode)
    {
        const Program program = Program::compile(builtinHeuristic(name).components(), mode);
        const std::vector<std::vector<double>> pool = terminalPool();
        double keys[kMaxComponents];
        std::size_t i = 0;
        for (auto _ : state)
        {
            program.evaluate(pool[i++ & 255].data(), keys);
            benchmark::DoNotOptimize(keys);
            benchmark::ClobberMemory();
        }
        state.SetItemsProcessed(state.iterations());
    }

    /** What the engine gets from Heuristic::compile(): the built-ins' native kernels. */
    void BM_ProgramPaper(benchmark::State &state)
    {
        evaluateProgram(state, "paper", Program::Mode::NativeWhenAvailable);
    }
    BENCHMARK(BM_ProgramPaper);

    void BM_ProgramEit(benchmark::State &state)
    {
        evaluateProgram(state, "eit", Program::Mode::NativeWhenAvailable);
    }
    BENCHMARK(BM_ProgramEit);

    /** What every other (e.g. GP-evolved) heuristic gets: the instruction interpreter. */
    void BM_InterpretedPaper(benchmark::State &state)
    {
        evaluateProgram(state, "paper", Program::Mode::Interpret);
    }
    BENCHMARK(BM_InterpretedPaper);

    void BM_InterpretedEit(benchmark::State &state)
    {
        evaluateProgram(state, "eit", Program::Mode::Interpret);
    }
    BENCHMARK(BM_InterpretedEit);

    void BM_TreeWalkPaper(benchmark::State &state)
    {
        const Heuristic paper = builtinHeuristic("paper");
        const std::vector<std::vector<double>> pool = terminalPool();
        double keys[kMaxComponents];
        std::size_t i = 0;
        for (auto _ : state)
        {
            paper.evaluate(pool[i++ & 255].data(), keys);
            benchmark::DoNotOptimize(keys);
            benchmark::ClobberMemory();
        }
        state.SetItemsProcessed(state.iterations());
    }
    BENCHMARK(BM_TreeWalkPaper);

    /** The same formula written directly in C++ with the same protections: the floor an interpreter can reach. */
    void BM_HandWrittenPaper(benchmark::State &state)
    {
        const std::vector<std::vector<double>> pool = terminalPool();
        double keys[2];
        std::size_t i = 0;
        for (auto _ : state)
        {
            const double *t = pool[i++ & 255].data();
            const double gt = saturate(t[index(Terminal::CostToComeTarget)]);
            const double us = saturate(t[index(Terminal::PotentialSource)]);
            const double ut = saturate(t[index(Terminal::PotentialTarget)]);
            const double wt = saturate(t[index(Terminal::ImportanceTarget)]);
            const double es = saturate(t[index(Terminal::EffortToGoSource)]);
            const double est = saturate(t[index(Terminal::EdgeEffort)]);
            const double dt = saturate(t[index(Terminal::EffortToComeTarget)]);
            keys[0] = saturated::divide(
                saturated::multiply(saturated::subtract(gt, 3.141592653589793),
                                    saturated::log(saturated::add(1.0, std::fabs(saturated::subtract(ut, us))))),
                saturated::add(1.0, wt));
            keys[1] = saturated::multiply(saturated::sqrt(saturated::add(es, est)), saturated::log(dt));
            benchmark::DoNotOptimize(keys);
            benchmark::ClobberMemory();
        }
        state.SetItemsProcessed(state.iterations());
    }
    BENCHMARK(BM_HandWrittenPaper);

    void BM_ParsePaper(benchmark::State &state)
    {
        const std::string text = *builtinHeuristicText("paper");
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(parseHeuristic(text));
        }
    }
    BENCHMARK(BM_ParsePaper);

    void BM_PrintAndHashPaper(benchmark::State &state)
    {
        const Heuristic paper = builtinHeuristic("paper");
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(paper.hash());
        }
    }
    BENCHMARK(BM_PrintAndHashPaper);

    void BM_CompilePaper(benchmark::State &state)
    {
        const Heuristic paper = builtinHeuristic("paper");
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(paper.compile());
        }
    }
    BENCHMARK(BM_CompilePaper);

    void BM_SimplifyPaper(benchmark::State &state)
    {
        const Heuristic paper = builtinHeuristic("paper");
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(paper.simplified());
        }
    }
    BENCHMARK(BM_SimplifyPaper);
}  // namespace
