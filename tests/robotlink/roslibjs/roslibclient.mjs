// A stock roslibjs client against `musb robot-sim`: list the topics (rosapi), call a service and get
// its answer (and a missing one its refusal), then drive the robot through /navigate_through_poses
// along in-floor points (a plan's waypoints): with roslib 2.x's Action and its result; roslib 1.x
// has no ROS 2 actions, so there the goal goes out as a raw send_action_goal and the robot's
// /amcl_pose shows it driving.
// usage: node roslibclient.mjs ROSLIB_PREFIX ws://127.0.0.1:PORT '[[x,y],…]'
import { createRequire } from 'node:module';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { existsSync } from 'node:fs';

const [prefix, url, pointsJson] = process.argv.slice(2);
const points = JSON.parse(pointsJson);
const modules = join(prefix, 'node_modules');
const require = createRequire(join(modules, 'noop.js'));

function fail(why) {
    console.error(`roslibjs: ${why}`);
    process.exit(1);
}
setTimeout(() => fail('timed out'), 60000).unref();

let ROSLIB;
const esm = join(modules, 'roslib', 'dist', 'RosLib.js');
const pkg = JSON.parse((await import('node:fs')).readFileSync(join(modules, 'roslib', 'package.json'), 'utf8'));
if (pkg.type === 'module' && existsSync(esm)) {
    if (typeof globalThis.WebSocket === 'undefined')
        globalThis.WebSocket = require('ws');
    ROSLIB = await import(pathToFileURL(esm).href);
} else {
    ROSLIB = require('roslib');
}
console.log(`roslib ${pkg.version}`);

const ros = new ROSLIB.Ros({ url });
await new Promise((resolve) => {
    ros.on('connection', resolve);
    ros.on('error', (e) => fail(`no connection: ${e && e.message ? e.message : e}`));
});

// 1. The topics, through /rosapi/topics.
const topics = await new Promise((resolve) => ros.getTopics(resolve, (e) => fail(`getTopics: ${e}`)));
if (!topics.topics.includes('/amcl_pose') || topics.topics.length !== topics.types.length)
    fail(`getTopics gave ${JSON.stringify(topics)}`);
console.log(`topics: ${topics.topics.join(' ')}`);

// 2. A service call and its answer; a service that does not exist and rosbridge's refusal.
const service = new ROSLIB.Service({ ros, name: '/rosapi/topics', serviceType: 'rosapi_msgs/srv/Topics' });
const answer = await new Promise((resolve) => service.callService({}, resolve, (e) => fail(`callService: ${e}`)));
if (!Array.isArray(answer.topics))
    fail(`callService gave ${JSON.stringify(answer)}`);
const missing = new ROSLIB.Service({ ros, name: '/no_such_service', serviceType: 'std_srvs/srv/Trigger' });
const refusal = await new Promise((resolve) => missing.callService({}, () => fail('a missing service answered'), resolve));
console.log(`missing service: ${refusal}`);

// 3. A goal through the plan's points; the robot drives them.
const stamped = ([x, y]) => ({
    header: { stamp: { sec: 0, nanosec: 0 }, frame_id: 'map' },
    pose: { position: { x, y, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
});
const goal = { poses: points.map(stamped), behavior_tree: '' };
const poseTopic = new ROSLIB.Topic({ ros, name: '/amcl_pose', messageType: 'geometry_msgs/msg/PoseWithCovarianceStamped' });
const poses = [];
poseTopic.subscribe((m) => poses.push(m.pose.pose.position));
if (typeof ROSLIB.Action === 'function') {
    const action = new ROSLIB.Action({ ros, name: '/navigate_through_poses', actionType: 'nav2_msgs/action/NavigateThroughPoses' });
    let feedback = 0;
    const result = await new Promise((resolve) => {
        action.sendGoal(goal, resolve, () => { feedback += 1; }, (e) => fail(`the goal failed: ${JSON.stringify(e)}`));
    });
    console.log(`goal result: ${JSON.stringify(result)} after ${feedback} feedback messages`);
} else {
    ros.callOnConnection({ op: 'send_action_goal', id: 'roslib1-goal', action: '/navigate_through_poses',
                           action_type: 'nav2_msgs/action/NavigateThroughPoses', args: goal, feedback: true });
}
const [lx, ly] = points[points.length - 1];
await new Promise((resolve) => {
    const check = setInterval(() => {
        const p = poses[poses.length - 1];
        if (p && Math.hypot(p.x - lx, p.y - ly) < 0.3) {
            clearInterval(check);
            resolve();
        }
    }, 100);
});
console.log(`the robot reached (${lx.toFixed(2)}, ${ly.toFixed(2)}) after ${poses.length} poses`);
ros.close();
process.exit(0);
