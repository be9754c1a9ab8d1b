# travel.map given as a list: an input error at that field.
robots:
  - {id: 1, start: [0, 0]}
tasks:
  - {id: 1, location: [0, 1], release: 0, deadline: 20, duration: 1, utility: 2}
travel: {map: [1, 2], speed: 1}
