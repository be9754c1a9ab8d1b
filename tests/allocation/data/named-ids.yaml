# Robots and tasks named by strings (and one integer id), for the command-line tests of `fleet allocate`.
robots:
  - {id: r0, start: [0, 0]}
  - {id: "dock-B", start: [4, 0]}
  - {id: 7, start: [2, 2]}
tasks:
  - {id: t3, location: [0, 1], release: 0, deadline: 20, duration: 1, utility: 2}
  - {id: "pick up", location: [4, 1], release: 0, deadline: 20, duration: 1, utility: 3}
  - {id: 12, location: [2, 3], release: 0, deadline: 20, duration: 1, utility: 1}
success_overrides:
  - {robot: r0, task: t3, success: 0.5}
travel:
  robot_to_task:
    - [1, 5, 5]
    - [5, 1, 5]
    - [3, 3, 1]
  task_to_task:
    - [0, 4, 4]
    - [4, 0, 4]
    - [4, 4, 0]
