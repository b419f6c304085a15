# 3-D networks: part of holzer::core.
target_sources(holzer_core PRIVATE member3d.cpp network.cpp network_assembly.cpp network_chains.cpp network_operator.cpp
                                   network_modes.cpp network_response.cpp network_tails.cpp planar_network.cpp
                                   mode_correlation.cpp damped_member.cpp damped_network.cpp
                                   network_transfer.cpp
                                   reference_networks.cpp)
