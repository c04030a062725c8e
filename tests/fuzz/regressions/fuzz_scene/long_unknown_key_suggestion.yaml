description:.the bundled cube, animated none, with its own material overrÙie, with its own máteri\l overrid: {¹aperture_radius:— 1.02}
