// The spanning forest is computed once by the builder and kept in the model; walk_forest
// (core/network.hpp) is the one walk that rebuilds positions along it (docs/architecture.md).
#include <catch2/catch.hpp>
#include <vector>

#include "core/network.hpp"
#include "tests/support/fixtures.hpp"

TEST_CASE("every shipped network: the model keeps its forest, walk_forest visits parents first", "[unit]") {
  for (const std::string& file : cablenet::testing::shipped_topology_files()) {
    INFO(file);
    const cablenet::Topology topo = cablenet::testing::build(cablenet::testing::read_json_file(file), file);
    const cablenet::Model& m = *topo.model;
    const cablenet::SpanningForest fresh = cablenet::build_forest(m);
    CHECK(m.forest.order == fresh.order);
    CHECK(m.forest.parent_link == fresh.parent_link);
    CHECK(m.forest.root == fresh.root);
    CHECK(m.forest.closing_links == fresh.closing_links);

    std::vector<int> visits(m.nodes.size(), 0);
    std::vector<int> order;
    cablenet::walk_forest(
        m,
        [&](int i) {
          CHECK(m.nodes[i]->prescribed());
          CHECK(cablenet::own_port(m, i) == 0);
          ++visits[i];
          order.push_back(i);
        },
        [&](const cablenet::ForestEdge& e) {
          REQUIRE(e.link == &m.links[m.forest.parent_link[e.node]]);
          CHECK(visits[e.parent] == 1);  // the parent was rebuilt before
          const cablenet::NodeElement* node = m.nodes[e.node].get();
          const cablenet::NodeElement* parent = m.nodes[e.parent].get();
          CHECK((e.node_at_end ? e.link->end : e.link->start) == node);
          CHECK((e.node_at_end ? e.link->start : e.link->end) == parent);
          CHECK(e.own_port == (e.node_at_end ? e.link->end_port : e.link->start_port));
          CHECK(e.parent_port == (e.node_at_end ? e.link->start_port : e.link->end_port));
          CHECK(cablenet::own_port(m, e.node) == e.own_port);
          CHECK(e.own_port == 0);  // every node binds its forest cable as port 0
          ++visits[e.node];
          order.push_back(e.node);
        });
    CHECK(order == m.forest.order);
    for (std::size_t i = 0; i < m.nodes.size(); ++i) CHECK(visits[i] == 1);
  }
}
