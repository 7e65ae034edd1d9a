# Override of hip_costmap.yaml (costmap.launch variant:=alpha_per_cell): the paper's
# stated intent for the normalisation, a lethal cell costs alpha = eta/H whatever else
# the grid holds, instead of its formula's grid-wide softmax (~alpha / lethal cells).
grid_softmax: 0
