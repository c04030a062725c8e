// The error kinds of the blursim command and their exit codes. They are defined with the models
// (models/common/errors.hpp), which throw them too; this header keeps the simulator's includes.
#pragma once

#include "models/common/errors.hpp"
