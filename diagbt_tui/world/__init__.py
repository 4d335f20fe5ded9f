"""The simulated apartment (pymunk), the robot, and its primitive behaviours."""
