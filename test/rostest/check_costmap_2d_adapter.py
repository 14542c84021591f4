#!/usr/bin/env python3
"""Publishes a 4 m x 3 m map (5 cm) with a wall at x = 2 m; checks costmap_2d's costmap made through the adapter."""
import unittest

import rospy
import rostest
from nav_msgs.msg import OccupancyGrid

W, H, WALL = 80, 60, 40


class Costmap2DAdapter(unittest.TestCase):
    def test_a_fleet_mapping_layer_runs_in_costmap_2d(self):
        grid = OccupancyGrid()
        grid.header.frame_id = "map"
        grid.info.resolution, grid.info.width, grid.info.height = 0.05, W, H
        grid.info.origin.position.x = -1.0
        grid.info.origin.orientation.w = 1.0
        grid.data = [100 if x == WALL else 0 for y in range(H) for x in range(W)]
        pub = rospy.Publisher("/map", OccupancyGrid, queue_size=1, latch=True)
        pub.publish(grid)
        deadline = rospy.Time.now() + rospy.Duration(30.0)
        costmap = None
        while rospy.Time.now() < deadline and not rospy.is_shutdown():  # until the master has the map's size
            costmap = rospy.wait_for_message("/costmap_node/costmap/costmap", OccupancyGrid, timeout=30.0)
            if (costmap.info.width, costmap.info.height) == (W, H) and max(costmap.data) == 100:
                break
        self.assertEqual((costmap.info.width, costmap.info.height), (W, H), "the master did not take the map's size")
        self.assertAlmostEqual(costmap.info.origin.position.x, -1.0, places=6)
        at = lambda x, y: costmap.data[y * W + x]
        self.assertEqual({at(WALL, y) for y in range(H)}, {100}, "the wall is not lethal")
        self.assertTrue(all(0 < at(WALL + 3, y) < 100 for y in range(H)), "costmap_2d's inflation did not follow")
        self.assertEqual({at(5, y) for y in range(H)}, {0}, "far from the wall is not free")


if __name__ == "__main__":
    rospy.init_node("check_costmap_2d_adapter")
    rostest.rosrun("fleet_mapping", "costmap_2d_adapter", Costmap2DAdapter)
