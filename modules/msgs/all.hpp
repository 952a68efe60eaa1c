// Every bus message type and topic.
#pragma once

#include "msgs/topics.hpp"
