#include "poise/stability/stability_at.hpp"
