// kestrel-tool dose-sources' --json for two sources (onboard/dose/README.md), the second without
// an ellipsoid (its covariance failed: nulls), for the station's tests with a scripted tool.
#pragma once

inline constexpr char kDoseSourcesJson[] =
    R"({"readings":201,"criterion":"QBIC","model_sources":2,"background_usvh":0.1,)"
    R"("transmission_per_surface":0.5,"sources":[{"position_m":[3.5,1.0,0.5],)"
    R"("position_sigma_m":[0.05,0.04,0.2],"ellipsoid_95_m":[0.6,0.15,0.1],)"
    R"("ellipsoid_axes":[[0,0,1],[1,0,0],[0,1,0]],"activity_usvh_1m":412.3,)"
    R"("activity_sigma_usvh_1m":9.87,"activity_95_usvh_1m":[393.0,431.6]},)"
    R"({"position_m":[1.0,-2.0,0.0],"position_sigma_m":[null,null,null],)"
    R"("ellipsoid_95_m":[null,null,null],"ellipsoid_axes":[[null,null,null],[null,null,null],)"
    R"([null,null,null]],"activity_usvh_1m":3.2,"activity_sigma_usvh_1m":null,)"
    R"("activity_95_usvh_1m":[null,null]}]})";
