# Variant of hip_costmap.yaml: no grass classifier, every band cell an obstacle, as the
# costmap was up to campaign v6 (records with costmap_variant "" from before it shipped
# replay with this variant).
grass_model: ""
