#!/usr/bin/python3
"""scripts/soak's patrol: once exploration says "explored" (or after ~start_after s), sends each robot in ~robots
a goal every ~period s, in turn from ~goals (x, y pairs in the map frame), so the fleet keeps driving, mapping and
planning for the whole soak."""
import geometry_msgs.msg
import rospy

from fleet_mapping.msg import ExplorationStatus


def main():
    rospy.init_node('soak_patrol')
    robots = rospy.get_param('~robots', ['robot1', 'robot2'])
    goals = rospy.get_param('~goals')
    period = rospy.get_param('~period', 40.0)
    start_after = rospy.get_param('~start_after', 600.0)
    state = {'explored': False}
    rospy.Subscriber('/exploration/status', ExplorationStatus, lambda m: state.update(explored=m.explored))
    pubs = {r: rospy.Publisher('/%s/goal_pose' % r, geometry_msgs.msg.PoseStamped, queue_size=1) for r in robots}
    begin = rospy.Time.now()
    k = 0
    rate = rospy.Rate(1.0)
    while not rospy.is_shutdown():
        rate.sleep()
        if not state['explored'] and (rospy.Time.now() - begin).to_sec() < start_after:
            continue
        for i, r in enumerate(robots):
            g = geometry_msgs.msg.PoseStamped()
            g.header.frame_id, g.header.stamp = 'map', rospy.Time.now()
            g.pose.position.x, g.pose.position.y = goals[(k + 3 * i) % len(goals)]
            g.pose.orientation.w = 1.0
            pubs[r].publish(g)
        rospy.loginfo('soak_patrol: goal set %d sent', k)
        k += 1
        rospy.sleep(period)


if __name__ == '__main__':
    main()
