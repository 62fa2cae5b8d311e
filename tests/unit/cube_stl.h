#pragma once

#include <string>

namespace gitstar_test
{
    /** An ASCII STL of an axis-aligned cube centred on the origin with the given side length, wound outwards. */
    inline std::string cubeStl(double side)
    {
        const double h = 0.5 * side;
        auto corner = [&](int i)
        {
            return std::to_string((i & 1) ? h : -h) + " " + std::to_string((i & 2) ? h : -h) + " " +
                   std::to_string((i & 4) ? h : -h);
        };
        const int triangles[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                      {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
        std::string text = "solid cube\n";
        for (const auto &t : triangles)
        {
            text += "facet normal 0 0 0\n outer loop\n";
            for (int k = 0; k < 3; ++k)
            {
                text += "  vertex " + corner(t[k]) + "\n";
            }
            text += " endloop\nendfacet\n";
        }
        return text + "endsolid cube\n";
    }
}  // namespace gitstar_test
