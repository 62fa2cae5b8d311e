#pragma once

#include <string>
#include <vector>

#include "gitstar/planner/scene/Scene.h"

namespace gitstar
{
    namespace scene
    {
        /** A text form of the objects that depends only on their geometry: objects are ordered by name, the
            shapes of one object by their own serialisation, numbers are printed with 17 significant digits
            (with -0 folded into 0) and quaternions are sign-normalised so that q and -q, the same rotation,
            serialise identically. */
        std::string canonicalSerialisation(const std::vector<SceneObject> &objects);

        /** Lower-case hex SHA-256 of data (OpenSSL EVP). */
        std::string sha256Hex(const std::string &data);
    }  // namespace scene
}  // namespace gitstar
