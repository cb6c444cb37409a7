axes: []
