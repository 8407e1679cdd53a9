#include "common/child_process.hpp"
