"""Models shared by several studies: the unicycle of Sec. 3.2-3.6 and its integrators
(:mod:`mamp.robots.unicycle`), and a simulated planar LiDAR (:mod:`mamp.robots.lidar`)."""
