string name
float64 sim_update_rate
float64 real_update_rate
float64 fps
