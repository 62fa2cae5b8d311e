// An outside OMPL program that uses the installed gitstar package.
#include <iostream>

#include <gitstar/planner/EITstar.h>
#include <gitstar/planner/Version.h>
#include <gitstar/planner/bench/PlannerFactory.h>
#include <gitstar/planner/problems/Problem.h>

int main()
{
    auto problem = gitstar::problems::makeProblem({"dividing_walls", 4u, 1u, 5e-6});
    auto setup = problem->makeSetup();
    // Our own planner class directly, as any OMPL user would, and GIT* through the factory.
    setup->setPlanner(std::make_shared<gitstar::EITstar>(setup->getSpaceInformation()));
    if (!setup->solve(1.0))
    {
        return 1;
    }
    setup->clear();
    setup->setPlanner(gitstar::PlannerFactory::create("gitstar:paper", setup->getSpaceInformation()));
    const auto status = setup->solve(1.0);
    std::cout << "gitstar " << gitstar::version() << ": " << (status ? "solved" : "not solved") << std::endl;
    return status ? 0 : 1;
}
