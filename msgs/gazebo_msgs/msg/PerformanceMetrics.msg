Header header

float64 real_time_factor
gazebo_msgs/SensorPerformanceMetric[] sensors
