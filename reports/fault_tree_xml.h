#pragma once
// fault_trees.xml: the cut sets of every configuration as Open-PSA Model Exchange
// Format fault trees (the input format of SCRAM and other PRA tools; docs/statistics.md,
// "Cut sets and fault trees"). Per configuration two trees: the estimate, whose top event by the
// rare-event sum is the failure risk P(attributable overrun), and the upper bound.
// Each tree's top gate is an OR of one AND per fault combination, holding the
// faults' basic events (shared by all trees, probability = the campaign's per
// landing) and one conditional basic event of that combination and configuration.

#include <ostream>

#include "campaign_statistics.h"

namespace isbs {

/// An Open-PSA identifier for `text`: every character outside [A-Za-z0-9-] becomes
/// '_' (configuration and fault names hold '+' and '#'); the original goes in a label.
std::string mef_identifier(std::string_view text);

void write_fault_trees_xml(std::ostream& out, const Campaign& campaign, const CampaignStatistics& statistics);

}  // namespace isbs
