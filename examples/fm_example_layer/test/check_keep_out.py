#!/usr/bin/env python3
"""Publishes a free 4 m x 4 m map (5 cm) and checks the costmap: lethal (100) in the keep-out zone, free elsewhere."""
import unittest

import rospy
import rostest
from nav_msgs.msg import OccupancyGrid


class KeepOut(unittest.TestCase):
    def test_zone_is_lethal_and_the_rest_free(self):
        grid = OccupancyGrid()
        grid.header.frame_id = "map"
        grid.info.resolution, grid.info.width, grid.info.height = 0.05, 80, 80
        grid.info.origin.orientation.w = 1.0
        grid.data = [0] * (80 * 80)
        pub = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        pub.publish(grid)
        costmap = rospy.wait_for_message("costmap", OccupancyGrid, timeout=20.0)
        self.assertEqual((costmap.info.width, costmap.info.height), (80, 80))
        inside = [costmap.data[y * 80 + x] for y in range(21, 29) for x in range(21, 39)]  # 1.05..1.45, 1.05..1.95
        outside = [costmap.data[y * 80 + x] for y in range(0, 80) for x in range(0, 80) if y > 32 or x > 42 or y < 18]
        self.assertEqual(set(inside), {100}, "the keep-out zone is not lethal")
        self.assertEqual(set(outside), {0}, "cells away from the zone are not free")


if __name__ == "__main__":
    rospy.init_node("check_keep_out")
    rostest.rosrun("fm_example_layer", "keep_out", KeepOut)
