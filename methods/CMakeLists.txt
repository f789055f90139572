# pb_methods
