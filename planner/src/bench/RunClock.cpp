#include "gitstar/planner/bench/RunClock.h"

#include <pthread.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace gitstar
{
    namespace bench
    {
        std::string toString(ClockKind kind)
        {
            return kind == ClockKind::PlannerCpu ? "cpu" : "wall";
        }

        ClockKind clockKindFromString(const std::string &text)
        {
            if (text == "wall")
            {
                return ClockKind::Wall;
            }
            if (text == "cpu")
            {
                return ClockKind::PlannerCpu;
            }
            throw std::invalid_argument("clock: '" + text + "' is not a clock; use 'wall' or 'cpu'");
        }

        RunClock::RunClock(ClockKind kind) : kind_(kind), wallStart_(std::chrono::steady_clock::now())
        {
            if (kind_ == ClockKind::PlannerCpu)
            {
                // The thread's own clock id, rather than CLOCK_THREAD_CPUTIME_ID, so that the monitor thread
                // reads this thread's time and not its own.
                const int error = pthread_getcpuclockid(pthread_self(), &cpuClock_);
                if (error != 0)
                {
                    throw std::system_error(error, std::generic_category(), "pthread_getcpuclockid");
                }
                cpuStart_ = cpuSeconds();
            }
        }

        double RunClock::cpuSeconds() const
        {
            timespec now{};
            if (clock_gettime(cpuClock_, &now) != 0)
            {
                throw std::system_error(errno, std::generic_category(), "clock_gettime on the planner's CPU clock");
            }
            return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
        }

        double RunClock::elapsed() const
        {
            return kind_ == ClockKind::PlannerCpu ? cpuSeconds() - cpuStart_ : wallElapsed();
        }

        BudgetDeadline::BudgetDeadline(const RunClock &clock, double budget)
            : clock_(clock), budget_(budget), earliestWall_(clock.wallElapsed() + budget - clock.elapsed())
        {
        }

        bool BudgetDeadline::reached()
        {
            const double wall = clock_.wallElapsed();
            if (wall < earliestWall_)
            {
                return false;
            }
            if (clock_.kind() == ClockKind::Wall)
            {
                return true;
            }
            const double left = budget_ - clock_.elapsed();
            if (left <= 0.0)
            {
                return true;
            }
            earliestWall_ = wall + left;
            return false;
        }
    }  // namespace bench
}  // namespace gitstar
