Header header                                   # stamp
gazebo_msgs/ContactState[] states            # array of geom pairs in contact
