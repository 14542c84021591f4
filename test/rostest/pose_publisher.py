#!/usr/bin/python3
"""A robot's pose as TF, 10 Hz: ~parent -> ~child at (~x, ~y). The fault tests kill this node as a robot's nodes die."""
import geometry_msgs.msg
import rospy
import tf2_ros


def main():
    rospy.init_node('pose_publisher')
    tf = geometry_msgs.msg.TransformStamped()
    tf.header.frame_id = rospy.get_param('~parent')
    tf.child_frame_id = rospy.get_param('~child')
    tf.transform.translation.x = rospy.get_param('~x')
    tf.transform.translation.y = rospy.get_param('~y')
    tf.transform.rotation.w = 1.0
    broadcaster = tf2_ros.TransformBroadcaster()
    rate = rospy.Rate(10.0)
    while not rospy.is_shutdown():
        tf.header.stamp = rospy.Time.now()
        broadcaster.sendTransform(tf)
        rate.sleep()


if __name__ == '__main__':
    try:
        main()
    except rospy.ROSInterruptException:
        pass
