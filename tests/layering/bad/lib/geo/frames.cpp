#include <thread>
#include "io/json_reader.hpp"
