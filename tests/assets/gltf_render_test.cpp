#include "assets/gltf_loader.hpp"
