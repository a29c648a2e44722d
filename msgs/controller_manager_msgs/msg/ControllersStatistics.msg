Header header
ControllerStatistics[] controller
