# Tests of the `rubble` command (placeholder until the lead's app tests land on main).
