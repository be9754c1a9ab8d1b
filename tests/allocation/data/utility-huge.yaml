# An allocation instance whose task utility is outside its range (1e9): refused with file:line: field.
# 3 robots, 8 tasks, explicit travel-time matrices in seconds, uncertain travel.
now: 0
robots:
  - {id: 1, start: [2, 3]}
  - {id: 2, start: [10, 3], ready: 4}
  - {id: 3, start: [6, 12]}
tasks:
  - {id: 1, location: [3, 5], release: 0, deadline: 20, duration: 3, utility: 1e308, success: 0.9}
  - {id: 2, location: [8, 4], release: 5, deadline: 18, duration: 2, utility: 1, success: 1.0}
  - {id: 3, location: [12, 8], release: 0, deadline: 30, duration: 4, utility: 3, success: 0.8, failure_duration: 2}
  - {id: 4, location: [5, 10], release: 10, deadline: 25, duration: 2, utility: 1, success: 0.95}
  - {id: 5, location: [9, 12], release: 15, deadline: 32, duration: 3, utility: 2, success: 0.7}
  - {id: 6, location: [1, 9], release: 0, deadline: 12, duration: 1, utility: 1, success: 1.0}
  - {id: 7, location: [11, 2], release: 20, deadline: 40, duration: 5, utility: 4, success: 0.6, failure_duration: 1}
  - {id: 8, location: [6, 7], release: 2, deadline: 9, duration: 2, utility: 2, success: 0.85}
travel:
  # Manhattan distances between the cells above, at 1 cell/s. Row = robot (in the order listed), column = task.
  robot_to_task:
    - [3, 7, 15, 10, 16, 7, 10, 8]
    - [9, 3, 7, 12, 10, 15, 2, 8]
    - [10, 10, 10, 3, 3, 8, 15, 5]
  task_to_task:
    - [0, 6, 12, 7, 13, 6, 11, 5]
    - [6, 0, 8, 9, 9, 12, 5, 5]
    - [12, 8, 0, 9, 7, 12, 7, 7]
    - [7, 9, 9, 0, 6, 5, 14, 4]
    - [13, 9, 7, 6, 0, 11, 12, 8]
    - [6, 12, 12, 5, 11, 0, 17, 7]
    - [11, 5, 7, 14, 12, 17, 0, 10]
    - [5, 5, 7, 4, 8, 7, 10, 0]
uncertainty:
  model: discrete      # each leg independently takes scale x nominal with this probability
  outcomes:
    - {probability: 0.25, scale: 0.75}
    - {probability: 0.5, scale: 1.0}
    - {probability: 0.25, scale: 1.5}
