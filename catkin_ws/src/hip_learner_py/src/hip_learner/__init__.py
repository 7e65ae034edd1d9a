"""HIP's learned component: q(tau | o), its data, training, export and scoring service.

Modules are ROS-free unless their name says otherwise (``ros_*``), so that data
collection, training and evaluation run without a ROS master.
"""
