#include "LinearMotionFlag.h"

#include <sstream>
#include <vector>

namespace gitstar::cli
{
    namespace
    {
        bool parseDouble(const std::string &text, double &value)
        {
            try
            {
                std::size_t used = 0;
                value = std::stod(text, &used);
                return used == text.size();
            }
            catch (...)
            {
                return false;
            }
        }
    }  // namespace

    bool parseLinearMotion(const std::string &text, v1::LinearMotion &motion, std::string &error)
    {
        std::vector<std::string> parts;
        std::stringstream in(text);
        std::string part;
        while (std::getline(in, part, ':'))
        {
            parts.push_back(part);
        }
        if (parts.size() != 3 && !(parts.size() == 4 && parts[3] == "link"))
        {
            error = "expected " + std::string(linearMotionSyntax) + ", got '" + text + "'";
            return false;
        }
        if (parts[0].empty())
        {
            error = "the link name is empty";
            return false;
        }
        motion.set_link(parts[0]);
        std::stringstream direction(parts[1]);
        std::string item;
        while (std::getline(direction, item, ','))
        {
            double value = 0.0;
            if (!parseDouble(item, value))
            {
                error = "direction: '" + item + "' is not a number";
                return false;
            }
            motion.add_direction(value);
        }
        if (motion.direction_size() != 3)
        {
            error = "direction: expected 3 comma-separated numbers DX,DY,DZ";
            return false;
        }
        double distance = 0.0;
        if (!parseDouble(parts[2], distance))
        {
            error = "distance: '" + parts[2] + "' is not a number of metres";
            return false;
        }
        motion.set_distance(distance);
        motion.set_link_frame(parts.size() == 4);
        return true;
    }
}  // namespace gitstar::cli
