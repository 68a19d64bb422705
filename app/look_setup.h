#pragma once
// The PictureLook of the look options (built with the renderer only).

#include "app/look_options.h"
#include "render/pictures.h"

namespace rubble::app {

/// The look the options ask for; errors name the option and the value.
sim::Result<render::PictureLook> lookFrom(const LookArgs& args);

}  // namespace rubble::app
