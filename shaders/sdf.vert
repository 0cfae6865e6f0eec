#include "quad.vert"
